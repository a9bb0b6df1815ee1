// A downstream tool: links the installed skydome and uses one thing from each layer it needs,
// the sun (core), the ENU frame (core), and the Embree ray caster (lidar), with no Embree, PCL
// or CGAL of its own.
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <vector>

#include "skydome/core/geodesy.hpp"
#include "skydome/core/solar_position.hpp"
#include "skydome/core/time.hpp"
#include "skydome/lidar/ray_caster.hpp"
#include "skydome/lidar/ray_scene.hpp"

int main() {
  const skydome::Geodetic origin{48.8443, 2.4237, 35.0};
  const skydome::EnuFrame frame(origin);
  const Eigen::Vector3d up_10m = frame.EnuFromGeodetic({origin.lat_deg, origin.lon_deg, 45.0});

  const Eigen::Vector3d sun = skydome::SunDirectionEnu(
      skydome::ComputeSolarPosition(skydome::ParseIso8601("2011-07-19T09:12:31Z"), origin));

  // One wall, 10 m east of the origin: a ray looking east hits it at 10 m.
  skydome::TriangleMesh wall;
  wall.vertices = {{10, -5, 0}, {10, 5, 0}, {10, 5, 20}, {10, -5, 20}};
  wall.triangles = {{0, 1, 2}, {0, 2, 3}};
  skydome::RayScene scene;
  scene.AddMesh(wall, skydome::GeometryClass::kBuilding, "wall");
  scene.Commit();
  const skydome::RayCaster caster(scene);
  std::vector<skydome::Ray> rays(1);
  rays[0].origin_enu = {0, 0, 2};
  rays[0].direction = {1, 0, 0};
  std::vector<skydome::Hit> hits(1);
  caster.Intersect(rays, hits);

  std::cout << "skydome consumer: 10 m up is ENU z = " << up_10m.z() << "; sun elevation "
            << std::asin(sun.z()) * 180.0 / M_PI << " deg; wall hit at " << hits[0].distance_m
            << " m (" << skydome::ToString(hits[0].cls) << ")\n";
  const bool ok = std::abs(up_10m.z() - 10.0) < 1e-6 && sun.z() > 0 &&
                  std::abs(hits[0].distance_m - 10.0f) < 1e-4f &&
                  hits[0].cls == skydome::GeometryClass::kBuilding;
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
