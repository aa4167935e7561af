cmake_minimum_required(VERSION 3.10)
project(laser_moving_obstacles)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(catkin REQUIRED COMPONENTS
  diagnostic_msgs
  diagnostic_updater
  dynamic_reconfigure
  geometry_msgs
  message_generation
  nav_msgs
  nodelet
  pluginlib
  rosbag
  roscpp
  sensor_msgs
  std_msgs
  tf2
  tf2_geometry_msgs
  tf2_msgs
  tf2_ros
  visualization_msgs
)
find_package(Eigen3 REQUIRED)
find_package(mrpt-slam REQUIRED)
find_package(mrpt-maps REQUIRED)
find_package(mrpt-obs REQUIRED)
find_package(nanoflann QUIET)

catkin_python_setup()

add_message_files(FILES GroundTruthObject.msg GroundTruthObjectArray.msg MovingObstacle.msg MovingObstacleArray.msg
  MovingObstaclePart.msg)
generate_messages(DEPENDENCIES geometry_msgs std_msgs)
generate_dynamic_reconfigure_options(cfg/Detector.cfg)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core ${PROJECT_NAME}_nodelet
  CATKIN_DEPENDS diagnostic_msgs diagnostic_updater dynamic_reconfigure geometry_msgs message_runtime nav_msgs nodelet roscpp
                 sensor_msgs std_msgs tf2 tf2_msgs tf2_ros visualization_msgs
  DEPENDS EIGEN3
)

# ---------------------------------------------------------------------------
# ROS-free core: everything under src/core, no ROS header allowed.
file(GLOB CORE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/core/*.cpp)
add_library(${PROJECT_NAME}_core ${CORE_SOURCES})
target_include_directories(${PROJECT_NAME}_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  ${EIGEN3_INCLUDE_DIR})
target_link_libraries(${PROJECT_NAME}_core PUBLIC mrpt::slam mrpt::maps mrpt::obs)
if(TARGET nanoflann::nanoflann)
  target_link_libraries(${PROJECT_NAME}_core PUBLIC nanoflann::nanoflann)
endif()
target_compile_options(${PROJECT_NAME}_core PRIVATE -Wall -Wextra -Wpedantic -Werror)
set_target_properties(${PROJECT_NAME}_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

# ---------------------------------------------------------------------------
# Every target below builds against ROS (the core above does not see its headers).
include_directories(${catkin_INCLUDE_DIRS})

# ROS wrapper: one class shared by the nodelet and the node.
file(GLOB ROS_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/ros/*.cpp)
list(FILTER ROS_SOURCES EXCLUDE REGEX ".*_main\\.cpp$")
add_library(${PROJECT_NAME}_nodelet ${ROS_SOURCES})
target_include_directories(${PROJECT_NAME}_nodelet PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(${PROJECT_NAME}_nodelet ${PROJECT_NAME}_core ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_nodelet ${PROJECT_NAME}_generate_messages_cpp ${PROJECT_NAME}_gencfg)
target_compile_options(${PROJECT_NAME}_nodelet PRIVATE -Wall -Wextra)

add_executable(detector_node src/ros/detector_node_main.cpp)
target_link_libraries(detector_node ${catkin_LIBRARIES})

# ---------------------------------------------------------------------------
# Offline tools: each src/tools/<name>.cpp (but the benchmarks and the memory soak, which are
# built with the tests from test/support and not installed) is an executable <name>.
file(GLOB TOOL_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/tools/*.cpp)
list(FILTER TOOL_SOURCES EXCLUDE REGEX ".*/(benchmark_[^/]*|memory_soak)\\.cpp$")
set(TOOL_TARGETS)
foreach(tool_source ${TOOL_SOURCES})
  get_filename_component(tool ${tool_source} NAME_WE)
  add_executable(${tool} ${tool_source})
  target_include_directories(${tool} PRIVATE ${PROJECT_SOURCE_DIR}/include)
  target_link_libraries(${tool} ${PROJECT_NAME}_nodelet ${PROJECT_NAME}_core ${catkin_LIBRARIES})
  add_dependencies(${tool} ${PROJECT_NAME}_generate_messages_cpp ${PROJECT_NAME}_gencfg)
  target_compile_options(${tool} PRIVATE -Wall -Wextra)
  list(APPEND TOOL_TARGETS ${tool})
endforeach()

# ---------------------------------------------------------------------------
# Python entry points (relays with /usr/bin/python3 in devel/lib). The test nodes of test/ros are
# not installed: rostest finds them in the source tree.
catkin_install_python(PROGRAMS
  scripts/tools/demo_evaluation
  scripts/tools/detector_rviz
  scripts/tools/detection_sweep
  scripts/tools/evaluate
  scripts/tools/hokuyo_sim
  scripts/tools/make_ground_truth
  scripts/tools/replay_dataset
  scripts/tools/reproduce_paper
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# ---------------------------------------------------------------------------
install(TARGETS ${PROJECT_NAME}_core ${PROJECT_NAME}_nodelet
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
install(TARGETS detector_node ${TOOL_TARGETS}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES nodelets.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY config launch rviz DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

# ---------------------------------------------------------------------------
if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  find_package(roslaunch REQUIRED)

  # The memory soak: the whole pipeline over simulated scans (scripts/benchmark --soak), a
  # developer's benchmark like the others: not installed.
  add_executable(memory_soak src/tools/memory_soak.cpp)
  target_include_directories(memory_soak PRIVATE ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/test/support)
  target_link_libraries(memory_soak ${PROJECT_NAME}_nodelet ${PROJECT_NAME}_core ${catkin_LIBRARIES})
  add_dependencies(memory_soak ${PROJECT_NAME}_generate_messages_cpp ${PROJECT_NAME}_gencfg)
  target_compile_options(memory_soak PRIVATE -Wall -Wextra)

  # Benchmarks: each src/tools/benchmark_<name>.cpp, on the core alone.
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    file(GLOB BENCHMARK_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/tools/benchmark_*.cpp)
    foreach(benchmark_source ${BENCHMARK_SOURCES})
      get_filename_component(benchmark_name ${benchmark_source} NAME_WE)
      add_executable(${benchmark_name} ${benchmark_source})
      target_link_libraries(${benchmark_name} ${PROJECT_NAME}_core benchmark::benchmark)
      target_include_directories(${benchmark_name} PRIVATE ${PROJECT_SOURCE_DIR}/test/support)
      target_compile_options(${benchmark_name} PRIVATE -Wall -Wextra)
    endforeach()
  else()
    message(STATUS "Google Benchmark not found: the benchmarks are not built (apt-get install libbenchmark-dev)")
  endif()

  file(GLOB CORE_TEST_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/test/core/*.cpp)
  catkin_add_gtest(core_tests ${CORE_TEST_SOURCES})
  target_link_libraries(core_tests ${PROJECT_NAME}_core)
  target_compile_definitions(core_tests PRIVATE LMO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(core_tests PRIVATE ${PROJECT_SOURCE_DIR}/test/support)

  file(GLOB LAUNCH_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/launch/*.launch)
  foreach(launch_file ${LAUNCH_FILES})
    roslaunch_add_file_check(${launch_file} USE_TEST_DEPENDENCIES IGNORE_UNSET_ARGS)
  endforeach()

  file(GLOB ROSTESTS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/test/ros/*.test)
  foreach(rostest_file ${ROSTESTS})
    add_rostest(${rostest_file} DEPENDENCIES detector_node ${PROJECT_NAME}_nodelet
                ${PROJECT_NAME}_generate_messages_py)
  endforeach()

  # ScanPipeline (LaserScan and TF in, detection out) without a ROS master.
  catkin_add_gtest(scan_pipeline_tests test/ros/scan_pipeline_test.cpp)
  target_include_directories(scan_pipeline_tests PRIVATE ${PROJECT_SOURCE_DIR}/test/support)
  target_link_libraries(scan_pipeline_tests ${PROJECT_NAME}_nodelet ${catkin_LIBRARIES})
  add_dependencies(scan_pipeline_tests ${PROJECT_NAME}_generate_messages_cpp)

  # The messages built from a detection: one obstacle per person, markers, clouds and poses.
  catkin_add_gtest(detection_messages_tests test/ros/detection_messages_test.cpp test/ros/navigation_outputs_test.cpp)
  target_include_directories(detection_messages_tests PRIVATE ${PROJECT_SOURCE_DIR}/test/core)
  target_link_libraries(detection_messages_tests ${PROJECT_NAME}_nodelet ${catkin_LIBRARIES})
  add_dependencies(detection_messages_tests ${PROJECT_NAME}_generate_messages_cpp)

  # ScanPipeline against fuzzed scans and TF, and the recorded streams that once crashed it.
  catkin_add_gtest(scan_pipeline_fuzz_tests test/ros/scan_pipeline_fuzz_test.cpp)
  target_link_libraries(scan_pipeline_fuzz_tests ${PROJECT_NAME}_nodelet ${catkin_LIBRARIES})
  add_dependencies(scan_pipeline_fuzz_tests ${PROJECT_NAME}_generate_messages_cpp)

  # Zero-copy check: a gtest that loads the detector nodelet into its own process;
  # test/ros/zero_copy.test (found by the rostest glob above) runs it.
  catkin_add_executable_with_gtest(zero_copy_test test/ros/zero_copy_test.cpp EXCLUDE_FROM_ALL)
  target_include_directories(zero_copy_test PRIVATE ${PROJECT_SOURCE_DIR}/include)
  target_link_libraries(zero_copy_test ${catkin_LIBRARIES})
  add_dependencies(zero_copy_test ${PROJECT_NAME}_generate_messages_cpp ${PROJECT_NAME}_nodelet)
  add_dependencies(tests zero_copy_test)

  # Python unit tests (pytest), reported as JUnit XML next to the other results.
  set(PYTEST_RESULTS ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/pytest-python.xml)
  catkin_run_tests_target("pytest" "python" "pytest-python.xml"
    COMMAND "/usr/bin/python3 -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/test/python --junitxml=${PYTEST_RESULTS}"
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()
