# libsceam_core: algorithms and data types, no I/O, no globals.
# Heavy libraries are confined to single files: Clipper to polygon/polygon_ops.cpp,
# CGAL to polygon/polygon_validation.cpp, PCL to scan_matching/icp_scan_matcher.cpp.
add_library(sceam_core
  src/geometry/polygon.cpp
  src/polygon/douglas_peucker.cpp
  src/polygon/polygon_ops.cpp
  src/polygon/polygon_preparation.cpp
)
add_library(sceam::core ALIAS sceam_core)
target_include_directories(sceam_core PUBLIC include)
target_link_libraries(sceam_core PUBLIC Eigen3::Eigen PRIVATE polyclipping)
