cmake_minimum_required(VERSION 3.10)
project(shelf_rearrangement)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

find_package(catkin REQUIRED COMPONENTS
  roscpp tf2 tf2_ros visualization_msgs trajectory_msgs sensor_msgs geometry_msgs std_msgs std_srvs
  message_generation)
find_package(Eigen3 REQUIRED)
find_package(Bullet REQUIRED)
find_package(ompl REQUIRED)
find_package(urdfdom REQUIRED)
find_package(orocos_kdl REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)
find_package(benchmark QUIET)

add_service_files(DIRECTORY src/ros/srv FILES Plan.srv LoadInstance.srv GenerateInstance.srv)
generate_messages(DEPENDENCIES std_msgs trajectory_msgs)

catkin_package(
  INCLUDE_DIRS src
  LIBRARIES shelf_rearrangement_core
  CATKIN_DEPENDS roscpp visualization_msgs trajectory_msgs sensor_msgs geometry_msgs std_msgs std_srvs
                 message_runtime)

# ---- The ROS-free core library: one folder per layer under src/shelf_rearrangement/ ----
file(GLOB_RECURSE CORE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/shelf_rearrangement/*.cpp)
add_library(shelf_rearrangement_core ${CORE_SOURCES})
target_include_directories(shelf_rearrangement_core PUBLIC
  ${PROJECT_SOURCE_DIR}/src ${EIGEN3_INCLUDE_DIR} ${BULLET_INCLUDE_DIRS} ${OMPL_INCLUDE_DIRS}
  ${urdfdom_INCLUDE_DIRS} ${orocos_kdl_INCLUDE_DIRS} ${YAML_CPP_INCLUDE_DIR})
target_compile_definitions(shelf_rearrangement_core PRIVATE
  SHELF_REARRANGEMENT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# A shared library's own functions may be inlined and called directly: the collision checks'
# small helpers (bounding-box tests) otherwise go through the PLT, a call each.
target_compile_options(shelf_rearrangement_core PRIVATE -fno-semantic-interposition)
# orocos-kdl before OMPL: both export their own copy of Eigen's JacobiSVD<MatrixXd>::allocate and
# the first library loaded serves every caller; with OMPL's, KDL's IK (LMA) finds no U and aborts
# on its assertion. Release binaries got KDL first only because they reference it directly.
target_link_libraries(shelf_rearrangement_core PUBLIC
  ${orocos_kdl_LIBRARIES} BulletCollision LinearMath ${OMPL_LIBRARIES} ${urdfdom_LIBRARIES}
  yaml-cpp Threads::Threads)

# ---- Command-line tool ----
file(GLOB TOOL_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/tools/*.cpp)
add_executable(rearrange ${TOOL_SOURCES})
target_link_libraries(rearrange shelf_rearrangement_core)

# ---- ROS node ----
file(GLOB NODE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/ros/*.cpp)
if(NODE_SOURCES)
  add_executable(planner_node ${NODE_SOURCES})
  target_include_directories(planner_node PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(planner_node shelf_rearrangement_core ${catkin_LIBRARIES})
  add_dependencies(planner_node ${PROJECT_NAME}_generate_messages_cpp)
endif()

install(TARGETS shelf_rearrangement_core rearrange
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY config launch_files urdf DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

# ---- Tests ----
if(CATKIN_ENABLE_TESTING)
  file(GLOB UNIT_TEST_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/test/unit/*.cpp)
  catkin_add_gtest(unit_tests ${UNIT_TEST_SOURCES} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  target_link_libraries(unit_tests shelf_rearrangement_core)
  target_compile_definitions(unit_tests PRIVATE SHELF_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/test/data")

  find_package(rostest REQUIRED)
  file(GLOB ROSTEST_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/test/integration/*.test)
  foreach(T ${ROSTEST_FILES})
    get_filename_component(NAME ${T} NAME_WE)
    add_rostest_gtest(${NAME} ${T} ${PROJECT_SOURCE_DIR}/test/integration/${NAME}.cpp)
    target_include_directories(${NAME} PRIVATE ${catkin_INCLUDE_DIRS})
    target_link_libraries(${NAME} shelf_rearrangement_core ${catkin_LIBRARIES})
    add_dependencies(${NAME} ${PROJECT_NAME}_generate_messages_cpp planner_node)
  endforeach()
endif()

# ---- Micro-benchmarks (Google Benchmark) ----
if(benchmark_FOUND)
  file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/test/benchmark/*.cpp)
  if(BENCH_SOURCES)
    add_executable(micro_benchmarks ${BENCH_SOURCES})
    target_link_libraries(micro_benchmarks shelf_rearrangement_core benchmark::benchmark)
  endif()
endif()
