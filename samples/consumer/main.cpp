// Links the installed skydome and uses one thing from each module it exports.
#include <cstdlib>
#include <iostream>

#include "skydome/core/geodesy.hpp"
#include "skydome/lidar/geometry_class.hpp"

int main() {
  const skydome::EnuFrame frame({48.8443, 2.4237, 35.0});
  const Eigen::Vector3d enu = frame.EnuFromGeodetic({48.8443, 2.4237, 45.0});
  const auto building = skydome::GeometryClassFromLasCode(6);
  std::cout << "skydome consumer: 10 m up is ENU z = " << enu.z() << ", LAS class 6 is "
            << skydome::ToString(building) << "\n";
  return (std::abs(enu.z() - 10.0) < 1e-6 && building == skydome::GeometryClass::kBuilding)
             ? EXIT_SUCCESS : EXIT_FAILURE;
}
