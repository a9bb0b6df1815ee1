#pragma once
// `skydome synth --city FILE`: a real city model (CityGML, OBJ, PLY, read with ReadMesh and
// LoadMeshEnu) as the true world, and a straight drive along its widest street near the centre.
#include <Eigen/Core>

#include "skydome/lidar/ray_scene.hpp"
#include "skydome/lidar/triangle_mesh.hpp"
#include "skydome/simulation/street_scene.hpp"

namespace skydome {

struct CityPathOptions {
  double cell_m = 1.0;            ///< raster of the building footprints
  double min_clearance_m = 4.0;   ///< distance the path keeps from every building
  double max_clearance_m = 25.0;  ///< beyond it the ground is open, not a street
  double max_length_m = 120.0;
  double min_length_m = 20.0;      ///< shorter runs are no street: InputError
  double search_radius_m = 200.0;  ///< around the ENU origin
  void Check() const;
};

/// A straight run of open ground between buildings.
struct CityPath {
  Eigen::Vector3d start_enu = Eigen::Vector3d::Zero();  ///< z: the ground height there
  double heading_deg = 0;                               ///< azimuth, clockwise from north
  double length_m = 0;
  double mean_clearance_m = 0;
};

/// The longest straight path (sampled every 5 degrees through points 4 m apart) that keeps
/// min_clearance_m from buildings, stays within max_clearance_m of one, and has buildings on both
/// sides of its middle (within max_clearance_m + 5 m), within the search radius. Ground height: the median of the
/// lowest heights of the buildings within 50 m of the path's middle. Throws InputError when the mesh has no building
/// near the origin or no such path exists.
CityPath FindCityPath(const TriangleMesh& city_enu, const CityPathOptions& options = {});

/// The city mesh as a StreetScene: its building triangles (walls, roofs by SurfaceKind; no
/// windows), a ground plane at `ground_z_m`, no procedural objects; `buildings` stays empty
/// (its solids are not known: CityInsideShare tests a point against the triangles instead).
StreetScene SceneFromCityMesh(const TriangleMesh& city_enu, double ground_z_m);

/// Whether a point lies inside a closed surface of a triangle soup (no solids, any orientation,
/// floors missing): `rays` (>= 1) steep upward rays from the point (elevations 50 to 90 deg, a
/// fixed spiral) are followed through every surface they cross in the committed `scene`; a point
/// outside every closed volume sees an even number of crossings, one inside an odd number. Steep
/// rays never meet the floors (below the point) and seldom cross two buildings, so a shared wall
/// or a gap in the model spoils few of them. Returns the share of rays with an odd count, in [0, 1].
double CityInsideShare(const RayScene& scene, const Eigen::Vector3d& point_enu, int rays = 48);

}  // namespace skydome
