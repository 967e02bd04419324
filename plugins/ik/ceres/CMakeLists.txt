find_package(Ceres REQUIRED)
reachgrasp_add_plugin(ik ceres SOURCES ceres_ik.cpp LIBRARIES Ceres::ceres)
