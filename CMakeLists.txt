cmake_minimum_required(VERSION 3.10)
project(shelf_rearrangement)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

find_package(catkin REQUIRED COMPONENTS
  roscpp visualization_msgs trajectory_msgs sensor_msgs geometry_msgs std_msgs std_srvs
  actionlib actionlib_msgs tf2_ros tf2_geometry_msgs interactive_markers message_generation)
find_package(Eigen3 REQUIRED)
find_package(Bullet REQUIRED)
find_package(ompl REQUIRED)
find_package(urdfdom REQUIRED)
find_package(orocos_kdl REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)
find_package(benchmark QUIET)
# catkin_package(DEPENDS) exports <NAME>_INCLUDE_DIRS and <NAME>_LIBRARIES to other packages. A
# library given by bare name there (OMPL's "ode", the imported targets of orocos-kdl and yaml-cpp)
# is looked for in this workspace only, so each is replaced by its file.
set(YAML_CPP_INCLUDE_DIRS ${YAML_CPP_INCLUDE_DIR})
foreach(VAR OMPL_LIBRARIES orocos_kdl_LIBRARIES YAML_CPP_LIBRARIES)
  set(FILES "")
  foreach(LIB ${${VAR}})
    if(TARGET ${LIB})
      get_target_property(LIB ${LIB} LOCATION)
    elseif(NOT IS_ABSOLUTE ${LIB} AND NOT LIB MATCHES "^-")
      find_library(${LIB}_FILE ${LIB} REQUIRED)
      set(LIB ${${LIB}_FILE})
    endif()
    list(APPEND FILES ${LIB})
  endforeach()
  set(${VAR} ${FILES})
endforeach()

set(SERVICE_FILES Plan.srv LoadInstance.srv GenerateInstance.srv SetInstance.srv)
set(MESSAGE_FILES ShelfObject.msg ShelfObjects.msg)
set(ACTION_FILES Rearrange.action)
add_message_files(DIRECTORY src/ros/msg FILES ${MESSAGE_FILES} NOINSTALL)
add_service_files(DIRECTORY src/ros/srv FILES ${SERVICE_FILES} NOINSTALL)
add_action_files(DIRECTORY src/ros/action FILES ${ACTION_FILES} NOINSTALL)
generate_messages(DEPENDENCIES std_msgs geometry_msgs trajectory_msgs actionlib_msgs)

# The core library's headers sit beside its sources (src/shelf_rearrangement/<layer>/). Other
# packages see them, and only them, through an include folder in the devel space where each layer
# is a link to its source folder; the install space gets copies in include/shelf_rearrangement/
# beside the generated service headers (devel/include, exported too).
file(GLOB CORE_LAYERS LIST_DIRECTORIES true ${PROJECT_SOURCE_DIR}/src/shelf_rearrangement/*)
set(CORE_INCLUDE_DIR ${CATKIN_DEVEL_PREFIX}/${CATKIN_GLOBAL_INCLUDE_DESTINATION}/shelf_rearrangement_core)
set(MESSAGE_INCLUDE_DIR ${CATKIN_DEVEL_PREFIX}/${CATKIN_GLOBAL_INCLUDE_DESTINATION})
file(MAKE_DIRECTORY ${CORE_INCLUDE_DIR}/${PROJECT_NAME} ${MESSAGE_INCLUDE_DIR})
foreach(LAYER ${CORE_LAYERS})
  if(IS_DIRECTORY ${LAYER})
    get_filename_component(LAYER_NAME ${LAYER} NAME)
    file(CREATE_LINK ${LAYER} ${CORE_INCLUDE_DIR}/${PROJECT_NAME}/${LAYER_NAME} SYMBOLIC)
  endif()
endforeach()

catkin_package(
  INCLUDE_DIRS ${CORE_INCLUDE_DIR} ${MESSAGE_INCLUDE_DIR}
  LIBRARIES shelf_rearrangement_core
  CATKIN_DEPENDS message_runtime std_msgs geometry_msgs trajectory_msgs actionlib_msgs
  DEPENDS orocos_kdl EIGEN3 BULLET OMPL urdfdom YAML_CPP)

# ---- The ROS-free core library: one folder per layer under src/shelf_rearrangement/ ----
file(GLOB_RECURSE CORE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/shelf_rearrangement/*.cpp)
add_library(shelf_rearrangement_core ${CORE_SOURCES})
target_include_directories(shelf_rearrangement_core PUBLIC
  ${CORE_INCLUDE_DIR} ${EIGEN3_INCLUDE_DIR} ${BULLET_INCLUDE_DIRS} ${OMPL_INCLUDE_DIRS}
  ${urdfdom_INCLUDE_DIRS} ${orocos_kdl_INCLUDE_DIRS} ${YAML_CPP_INCLUDE_DIR})
# The package's folder (config/, urdf/) is found at run time beside the installed library; the
# source folder is the fallback for the devel space.
target_compile_definitions(shelf_rearrangement_core PRIVATE
  SHELF_REARRANGEMENT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# A shared library's own functions may be inlined and called directly: the collision checks'
# small helpers (bounding-box tests) otherwise go through the PLT, a call each.
target_compile_options(shelf_rearrangement_core PRIVATE -fno-semantic-interposition)
# orocos-kdl before OMPL, here and in DEPENDS: both export Eigen's JacobiSVD<MatrixXd> as weak
# symbols, built differently, and KDL's IK binds to whichever library is loaded first. OMPL's
# breaks it (an Eigen assertion in ChainIkSolverPos_LMA, wrong IK where asserts are off).
target_link_libraries(shelf_rearrangement_core PUBLIC
  ${orocos_kdl_LIBRARIES} BulletCollision LinearMath ${OMPL_LIBRARIES} ${urdfdom_LIBRARIES}
  ${YAML_CPP_LIBRARIES} Threads::Threads)
# An executable's own list decides first, and CMake puts orocos-kdl after the ROS libraries that
# need it, behind OMPL. So whatever links the library names orocos-kdl first of all, kept even
# where nothing of the executable's own calls it.
target_link_options(shelf_rearrangement_core INTERFACE
  "LINKER:--push-state,--no-as-needed" ${orocos_kdl_LIBRARIES} "LINKER:--pop-state")

# ---- Command-line tool ----
file(GLOB TOOL_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/tools/*.cpp)
add_executable(rearrange ${TOOL_SOURCES})
target_link_libraries(rearrange shelf_rearrangement_core)

# ---- ROS node ----
# The messages made from the library's results (markers, trajectory, ~plan response) use message
# types only: a library of their own, which the unit tests link without a master. Static, so the
# node carries it and nothing more is installed.
add_library(planner_node_messages STATIC src/ros/plan_messages.cpp src/ros/scene_markers.cpp
  src/ros/instance_messages.cpp src/ros/plan_markers.cpp src/ros/instance_edits.cpp src/ros/editor_markers.cpp)
target_include_directories(planner_node_messages PUBLIC ${catkin_INCLUDE_DIRS})
target_link_libraries(planner_node_messages PUBLIC shelf_rearrangement_core ${catkin_LIBRARIES})
add_dependencies(planner_node_messages ${PROJECT_NAME}_generate_messages_cpp)
add_executable(planner_node src/ros/planner_node.cpp src/ros/planner_node_action.cpp
  src/ros/planner_node_objects.cpp src/ros/instance_editor.cpp src/ros/planner_node_main.cpp)
target_link_libraries(planner_node planner_node_messages)

# ---- Install space ----
# The workspace holds this package as links to the checkout's entries (see the Makefile), and
# install() copies a link as a link: everything is installed from the checkout's real paths, and
# the package.xml catkin_package() installed (a link) is replaced by the file.
get_filename_component(PACKAGE_ROOT ${PROJECT_SOURCE_DIR}/package.xml REALPATH)
get_filename_component(PACKAGE_ROOT ${PACKAGE_ROOT} DIRECTORY)
install(CODE "file(REMOVE \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CATKIN_PACKAGE_SHARE_DESTINATION}/package.xml\")")
install(FILES ${PACKAGE_ROOT}/package.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(TARGETS shelf_rearrangement_core
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
install(TARGETS rearrange planner_node RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY ${PACKAGE_ROOT}/src/shelf_rearrangement/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION}
  FILES_MATCHING PATTERN "*.h")
install(DIRECTORY ${PACKAGE_ROOT}/config ${PACKAGE_ROOT}/launch_files ${PACKAGE_ROOT}/urdf
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
# srv/, msg/ and action/ where rossrv and other packages' tools look for them.
list(TRANSFORM SERVICE_FILES PREPEND ${PACKAGE_ROOT}/src/ros/srv/ OUTPUT_VARIABLE SERVICE_PATHS)
install(FILES ${SERVICE_PATHS} DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/srv)
list(TRANSFORM MESSAGE_FILES PREPEND ${PACKAGE_ROOT}/src/ros/msg/ OUTPUT_VARIABLE MESSAGE_PATHS)
install(FILES ${MESSAGE_PATHS} DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/msg)
list(TRANSFORM ACTION_FILES PREPEND ${PACKAGE_ROOT}/src/ros/action/ OUTPUT_VARIABLE ACTION_PATHS)
install(FILES ${ACTION_PATHS} DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/action)
catkin_install_python(PROGRAMS ${PACKAGE_ROOT}/src/tools/plot_results.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# ---- Tests ----
if(CATKIN_ENABLE_TESTING)
  # Unit tests: one gtest binary per component, test_<component> from test/unit/test_<component>.cpp
  # (test/unit/ros/ for the node's message building, which needs message types but no master).
  # A new component's tests go in a file of their own and its name in these lists.
  set(UNIT_TESTS bad_input buffer_bound collision config experiment grasp_model_search grasps invalidity_detector
    monotone_solver motion_checker outcome perts plan_hooks planner playback roadmap robot sampling_planner scene
    scenes swept_cells time_parameterization validator)
  set(MESSAGE_TESTS editor instance_messages plan_messages scene_markers)
  # The fixtures the unit tests share: default scene and robot, the small roadmap, synthetic cases.
  add_library(unit_test_support STATIC EXCLUDE_FROM_ALL test/unit/test_support.cpp test/unit/small_roadmap.cpp
    test/unit/synthetic_cases.cpp)
  target_include_directories(unit_test_support PUBLIC ${PROJECT_SOURCE_DIR}/test/unit)
  target_link_libraries(unit_test_support PUBLIC shelf_rearrangement_core GTest::gtest)
  target_compile_definitions(unit_test_support PUBLIC SHELF_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/test/data")
  foreach(C ${UNIT_TESTS})
    catkin_add_gtest(test_${C} test/unit/test_${C}.cpp WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    target_link_libraries(test_${C} unit_test_support)
  endforeach()
  # The sharded experiment's test runs the command-line tool under GNU parallel.
  target_compile_definitions(test_experiment PRIVATE REARRANGE_BIN="$<TARGET_FILE:rearrange>")
  add_dependencies(test_experiment rearrange)
  foreach(C ${MESSAGE_TESTS})
    catkin_add_gtest(test_${C} test/unit/ros/test_${C}.cpp WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    target_include_directories(test_${C} PRIVATE ${PROJECT_SOURCE_DIR}/src/ros)
    target_link_libraries(test_${C} planner_node_messages unit_test_support)
  endforeach()

  find_package(rostest REQUIRED)
  file(GLOB ROSTEST_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/test/integration/*.test)
  foreach(T ${ROSTEST_FILES})
    get_filename_component(NAME ${T} NAME_WE)
    add_rostest_gtest(${NAME} ${T} ${PROJECT_SOURCE_DIR}/test/integration/${NAME}.cpp
      ${PROJECT_SOURCE_DIR}/test/integration/rostest_main.cpp)
    target_compile_definitions(${NAME} PRIVATE ROSTEST_NODE_NAME="${NAME}_test")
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
