# libsceam_core: algorithms and data types, no I/O, no globals.
# Heavy libraries are confined to single files: Clipper to polygon/polygon_ops.cpp,
# CGAL to polygon/polygon_validation.cpp, PCL to scan_matching/icp_scan_matcher.cpp (a
# shared object of its own, see below).
# CGAL's usage requirements (-frounding-math among them) stay on its one file.
add_library(sceam_cgal OBJECT src/polygon/polygon_validation.cpp)
target_include_directories(sceam_cgal PRIVATE include)
target_link_libraries(sceam_cgal PRIVATE CGAL::CGAL Eigen3::Eigen)

add_library(sceam_core
  src/depth/boundary_distance.cpp
  src/exploration/viewpoint_detector.cpp
  src/exploration/viewpoint_options.cpp
  src/exploration/frontier_strategy.cpp
  src/exploration/goal_sequencer.cpp
  src/exploration/isceam_meshes.cpp
  src/exploration/isceam_strategy.cpp
  src/exploration/plan.cpp
  src/exploration/sceam_memory.cpp
  src/exploration/sceam_strategy.cpp
  src/exploration/strategy_factory.cpp
  src/exploration/strategy_state.cpp
  src/frontier/wavefront_frontier_detector.cpp
  src/grid/grid_raster.cpp
  src/grid/planning_grid.cpp
  src/grid/planning_grid_from_occupancy.cpp
  src/planning/geodesic_distances.cpp
  src/planning/grid_search.cpp
  src/planning/traversability_grid.cpp
  src/tsp/ant_colony.cpp
  src/tsp/held_karp.cpp
  src/tsp/local_search.cpp
  src/tsp/open_path.cpp
  src/tsp/open_path_solver.cpp
  src/geometry/polygon.cpp
  src/geometry/polygon_containment.cpp
  src/grid/frontier_cells.cpp
  src/grid/map_server_export.cpp
  src/grid/occupancy_grid.cpp
  src/grid/ray_casting.cpp
  src/gp/gaussian_process.cpp
  src/gp/kernel_sums.cpp
  src/io/floor_plan_json.cpp
  src/io/grey_image.cpp
  src/io/map_yaml.cpp
  src/io/raster_floor_plan.cpp
  src/io/carmen_log.cpp
  src/mapping/carmen_replay.cpp
  src/mapping/mapper.cpp
  src/mapping/odometry_drift.cpp
  src/mapping/polygon_map.cpp
  src/mapping/trajectory.cpp
  src/render/bar_chart.cpp
  src/render/bitmap_font.cpp
  src/render/colormap.cpp
  src/render/draw_list.cpp
  src/render/map_view.cpp
  src/render/mesh_view.cpp
  src/render/offscreen_renderer.cpp
  src/render/png_encoder.cpp
  src/polygon/douglas_peucker.cpp
  src/polygon/polygon_ops.cpp
  src/polygon/polygon_preparation.cpp
  src/peaks/coverage_peaks.cpp
  src/peaks/mesh_normalization.cpp
  src/peaks/peak_local_max.cpp
  src/peaks/plateau_centre.cpp
  src/peaks/prominence_peaks.cpp
  src/sampling/uniform_sampler.cpp
  src/scan/laser_scan.cpp
  src/scan/scan_validation.cpp
  src/scan_matching/point_map.cpp
  src/scan_matching/scan_matcher.cpp
  src/scan_matching/scan_normals.cpp
  src/simulation/differential_drive.cpp
  src/simulation/exploration_run.cpp
  src/simulation/explorable_space.cpp
  src/simulation/house_generator.cpp
  src/simulation/in_process_exploration_service.cpp
  src/simulation/map_coverage.cpp
  src/simulation/navigator.cpp
  src/simulation/oracle_tour.cpp
  src/simulation/path_follower.cpp
  src/simulation/path_repetition.cpp
  src/simulation/room_map.cpp
  src/simulation/room_partition.cpp
  src/simulation/run_metrics.cpp
  src/simulation/run_record.cpp
  src/simulation/simulated_lidar.cpp
  src/simulation/wall_index.cpp
  src/simulation/world.cpp
)
add_library(sceam::core ALIAS sceam_core)
target_include_directories(sceam_core PUBLIC include)
target_link_libraries(sceam_core PUBLIC Eigen3::Eigen
                                  PRIVATE polyclipping PNG::PNG nlohmann_json::nlohmann_json sceam_cgal)
# PCL (ICP) lives in its own shared object, compiled for PCL's baseline ISA: Debian's PCL is
# built without AVX, and mixing Eigen alignments across that boundary crashes. It must not
# be a file of this static library: Eigen's inline allocator differs between the two ISAs
# (hand-made 32-byte alignment under AVX, plain malloc below), and a linker free to pick
# one file's out-of-line copy of aligned_malloc and another's of aligned_free frees
# memory malloc never gave (ASan's finding at clang -O1). Hidden visibility and
# -Bsymbolic keep every Eigen and PCL template the object instantiates bound inside it;
# only IcpScanMatcher is exported, and only std and fixed-size Eigen types cross.
# registration pulls in VTK as an optional dependency of pcl_2d; Debian's VTK config
# fails without MPI and ICP needs none of it.
set(CMAKE_DISABLE_FIND_PACKAGE_VTK ON)
find_package(PCL 1.13 REQUIRED COMPONENTS common registration kdtree search)
add_library(sceam_icp SHARED src/scan_matching/icp_scan_matcher.cpp)
set_target_properties(sceam_icp PROPERTIES
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
target_include_directories(sceam_icp PUBLIC include)
# -Wno-array-bounds: GCC 12 false positive inside PCL's SVD headers.
target_compile_options(sceam_icp PRIVATE -march=x86-64 -mtune=generic -Wno-array-bounds)
target_link_options(sceam_icp PRIVATE -Wl,-Bsymbolic)
target_link_libraries(sceam_icp PUBLIC Eigen3::Eigen
                                PRIVATE ${PCL_COMMON_LIBRARIES} ${PCL_REGISTRATION_LIBRARIES}
                                        ${PCL_KDTREE_LIBRARIES} ${PCL_SEARCH_LIBRARIES})
target_link_libraries(sceam_core PUBLIC sceam_icp)
# OSMesa (software OpenGL, no display needed) is included by render/offscreen_renderer.cpp
# alone.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
target_link_libraries(sceam_core PRIVATE PkgConfig::OSMESA)
