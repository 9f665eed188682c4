cmake_minimum_required(VERSION 3.16)
project(hairl LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)
# CI turns warnings into errors (HAIRL_WERROR=ON); local builds stay lenient.
option(HAIRL_WERROR "Treat warnings as errors" OFF)
if(HAIRL_WERROR)
  add_compile_options(-Werror)
endif()

find_package(catkin REQUIRED COMPONENTS
  roscpp std_msgs std_srvs sensor_msgs geometry_msgs rosgraph_msgs
  tf2 tf2_ros tf2_msgs rosbag visualization_msgs message_generation)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(mujoco REQUIRED)
find_package(Torch REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)

add_message_files(FILES Action.msg DemoInfo.msg Observation.msg
  OptionSwitch.msg RecordProgress.msg TrainProgress.msg)
add_service_files(FILES Evaluate.srv GetInfo.srv LoadCheckpoint.srv
  RecordDemos.srv Reset.srv RolloutJob.srv SetOption.srv Step.srv Train.srv)
generate_messages(DEPENDENCIES std_msgs)

# Downstream catkin packages get MuJoCo's and Eigen's paths through catkin.
get_target_property(mujoco_INCLUDE_DIRS mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
get_target_property(mujoco_LIBRARIES mujoco::mujoco IMPORTED_LOCATION_NONE)
catkin_package(
  INCLUDE_DIRS include
  LIBRARIES hairl_core hairl_learning hairl_ros hairl_viz
  CATKIN_DEPENDS roscpp std_msgs std_srvs sensor_msgs geometry_msgs
                 rosgraph_msgs tf2_ros visualization_msgs message_runtime
  DEPENDS mujoco EIGEN3)

# The ROS-free core, in two libraries so that the simulator does not load
# LibTorch: tasks and simulation, then learning (networks, RL, checkpoints).
add_library(hairl_core
  src/core/config.cpp
  src/core/random.cpp
  src/core/thread_pool.cpp
  src/il/demonstrations.cpp
  src/sim/env.cpp
  src/sim/env_batch.cpp
  src/sim/model.cpp
  src/sim/pacer.cpp
  src/sim/scene.cpp
  src/sim/tasks/ant.cpp
  src/sim/tasks/antgoal.cpp
  src/sim/tasks/antpush.cpp
  src/sim/tasks/hopper.cpp
  src/sim/tasks/maze_ant.cpp
  src/sim/tasks/patrol.cpp
  src/sim/tasks/planar_walker.cpp
  src/sim/tasks/tasks.cpp
  src/sim/tasks/walker2d.cpp)
target_include_directories(hairl_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(hairl_core PUBLIC mujoco::mujoco Eigen3::Eigen Threads::Threads
  PRIVATE yaml-cpp)

add_library(hairl_learning
  src/io/checked_file.cpp
  src/io/checkpoint.cpp
  src/io/learning_curve.cpp
  src/io/metrics.cpp
  src/io/reward_checkpoint.cpp
  src/io/run_record.cpp
  src/il/adversarial_reward.cpp
  src/il/behaviour_cloning.cpp
  src/il/demo_batch.cpp
  src/il/discriminator_replay.cpp
  src/il/estep.cpp
  src/il/label_agreement.cpp
  src/il/learned_reward.cpp
  src/il/progress.cpp
  src/il/run_summary.cpp
  src/il/successors.cpp
  src/il/trainer.cpp
  src/il/trainer_config.cpp
  src/il/trainer_report.cpp
  src/il/trainer_state.cpp
  src/nn/antpush_expert.cpp
  src/nn/discriminator.cpp
  src/nn/flat_policy.cpp
  src/nn/mlp.cpp
  src/nn/optimizer_state.cpp
  src/nn/option_policy.cpp
  src/nn/policy.cpp
  src/nn/posterior.cpp
  src/nn/threads.cpp
  src/rl/collector.cpp
  src/rl/control_limits.cpp
  src/rl/evaluation.cpp
  src/rl/expert_training.cpp
  src/rl/gae.cpp
  src/rl/policy_runner.cpp
  src/rl/ppo.cpp
  src/rl/ppo_run.cpp
  src/rl/reward_scaler.cpp
  src/rl/rollout_slice.cpp
  src/rl/segments.cpp
  src/rl/slice_job.cpp)
target_link_libraries(hairl_learning PUBLIC hairl_core ${TORCH_LIBRARIES}
  PRIVATE ZLIB::ZLIB ${CMAKE_DL_LIBS})
# <torch/torch.h> costs ~18 s per file: compile it once.
target_precompile_headers(hairl_learning PRIVATE <torch/torch.h>)

# The ROS adapter: demonstration bags (rosbag, no master needed).
add_library(hairl_ros src/ros/bag_contents.cpp src/ros/bag_poses.cpp
  src/ros/demo_bag.cpp src/ros/demo_recording.cpp src/ros/launch_end.cpp
  src/ros/scene_markers.cpp)
target_include_directories(hairl_ros PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(hairl_ros PUBLIC hairl_core ${catkin_LIBRARIES})
add_dependencies(hairl_ros ${PROJECT_NAME}_generate_messages_cpp)

add_executable(hairl_import src/tools/hairl_import.cpp)
target_include_directories(hairl_import PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(hairl_import hairl_ros hairl_learning)
target_compile_definitions(hairl_import PRIVATE
  HAIRL_MODEL_DIR="${CMAKE_CURRENT_SOURCE_DIR}/models")
add_executable(hairl_bench_demos src/tools/hairl_bench_demos.cpp)
target_include_directories(hairl_bench_demos PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(hairl_bench_demos hairl_ros)
add_executable(hairl_demos src/tools/hairl_demos.cpp)
target_include_directories(hairl_demos PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(hairl_demos hairl_ros)
# The demonstration tools are on PATH once devel/setup.bash is sourced.
# The command-line tools (not nodes) go on PATH once the workspace is
# sourced, so that every README command works as written; nodes stay under
# lib/hairl for rosrun and launch files.
set(hairl_tools hairl_import hairl_demos hairl_train hairl_evaluate
  hairl_reward hairl_render compose_antpush_expert)

# Nodes: translation between ROS and the core, nothing more.
add_executable(sim_node src/nodes/sim_node.cpp)
target_include_directories(sim_node PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(sim_node hairl_ros ${catkin_LIBRARIES})
add_dependencies(sim_node ${PROJECT_NAME}_generate_messages_cpp)

add_executable(policy_node src/nodes/policy_node.cpp)
target_include_directories(policy_node PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(policy_node hairl_learning ${catkin_LIBRARIES})
add_dependencies(policy_node ${PROJECT_NAME}_generate_messages_cpp)

add_executable(rollout_worker src/nodes/rollout_worker.cpp)
target_include_directories(rollout_worker PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(rollout_worker hairl_learning ${catkin_LIBRARIES})
add_dependencies(rollout_worker ${PROJECT_NAME}_generate_messages_cpp)

add_executable(demo_recorder src/nodes/demo_recorder.cpp)
target_include_directories(demo_recorder PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(demo_recorder hairl_ros ${catkin_LIBRARIES})
add_dependencies(demo_recorder ${PROJECT_NAME}_generate_messages_cpp)

# A training run started from a config, requested settings and demo bags:
# hairl_train and trainer_node start theirs through it.
add_library(hairl_runs src/il/run_start.cpp)
target_include_directories(hairl_runs PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(hairl_runs PUBLIC hairl_ros hairl_learning)
add_dependencies(hairl_runs ${PROJECT_NAME}_generate_messages_cpp)

add_executable(trainer_node src/nodes/trainer_node.cpp
  src/nodes/rollout_workers.cpp)
target_include_directories(trainer_node PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(trainer_node hairl_runs hairl_viz
  ${catkin_LIBRARIES})
add_dependencies(trainer_node ${PROJECT_NAME}_generate_messages_cpp)

# Benchmarks (make bench).
add_executable(hairl_bench src/tools/hairl_bench.cpp)
target_link_libraries(hairl_bench hairl_core)
add_executable(hairl_bench_options src/tools/hairl_bench_options.cpp)
target_link_libraries(hairl_bench_options hairl_learning)
target_compile_definitions(hairl_bench_options PRIVATE
  HAIRL_MODEL_DIR="${CMAKE_CURRENT_SOURCE_DIR}/models")
add_executable(hairl_bench_policy src/tools/hairl_bench_policy.cpp)
target_link_libraries(hairl_bench_policy hairl_learning)
add_executable(hairl_bench_workers src/tools/hairl_bench_workers.cpp)
target_link_libraries(hairl_bench_workers hairl_learning)
add_executable(hairl_bench_ros src/tools/hairl_bench_ros.cpp)
target_include_directories(hairl_bench_ros PRIVATE include ${catkin_INCLUDE_DIRS})
target_link_libraries(hairl_bench_ros ${catkin_LIBRARIES})
add_dependencies(hairl_bench_ros ${PROJECT_NAME}_generate_messages_cpp)

add_executable(watch_episodes src/tools/watch_episodes.cpp)
target_include_directories(watch_episodes PRIVATE ${catkin_INCLUDE_DIRS}
  ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(watch_episodes ${catkin_LIBRARIES})
add_dependencies(watch_episodes ${PROJECT_NAME}_generate_messages_cpp)

# Expert training (PPO on the true reward).
add_executable(train_expert src/tools/train_expert.cpp)
target_link_libraries(train_expert hairl_learning)
target_compile_definitions(train_expert PRIVATE
  HAIRL_MODEL_DIR="${CMAKE_CURRENT_SOURCE_DIR}/models")

add_executable(compose_antpush_expert src/tools/compose_antpush_expert.cpp)
target_link_libraries(compose_antpush_expert hairl_learning)

# Learning from demonstrations without ROS running.
add_executable(hairl_train src/tools/hairl_train.cpp)
target_include_directories(hairl_train PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(hairl_train hairl_runs)
target_compile_definitions(hairl_train PRIVATE
  HAIRL_MODEL_DIR="${CMAKE_CURRENT_SOURCE_DIR}/models")

# Offscreen pictures and videos (OSMesa, ffmpeg): apart, so that nothing
# else links OpenGL.
find_library(OSMESA_LIBRARY OSMesa REQUIRED)
add_library(hairl_viz src/viz/episode_film.cpp src/viz/offscreen_renderer.cpp
  src/viz/video_writer.cpp)
target_link_libraries(hairl_viz PUBLIC hairl_core PRIVATE ${OSMESA_LIBRARY})

add_executable(hairl_render src/tools/hairl_render.cpp)
target_link_libraries(hairl_render hairl_viz hairl_ros hairl_learning)
target_compile_definitions(hairl_render PRIVATE
  HAIRL_MODEL_DIR="${CMAKE_CURRENT_SOURCE_DIR}/models")

add_executable(hairl_evaluate src/tools/hairl_evaluate.cpp)
target_include_directories(hairl_evaluate PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(hairl_evaluate hairl_ros hairl_learning)
target_compile_definitions(hairl_evaluate PRIVATE
  HAIRL_MODEL_DIR="${CMAKE_CURRENT_SOURCE_DIR}/models")

add_executable(hairl_reward src/tools/hairl_reward.cpp)
target_include_directories(hairl_reward PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(hairl_reward hairl_ros hairl_learning)
target_compile_definitions(hairl_reward PRIVATE
  HAIRL_MODEL_DIR="${CMAKE_CURRENT_SOURCE_DIR}/models")

# A scripted demo of the simulator node (make run).
add_executable(sim_demo src/tools/sim_demo.cpp)
target_include_directories(sim_demo PRIVATE include ${catkin_INCLUDE_DIRS})
target_link_libraries(sim_demo ${catkin_LIBRARIES})
add_dependencies(sim_demo ${PROJECT_NAME}_generate_messages_cpp)

set_target_properties(${hairl_tools} PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_GLOBAL_BIN_DESTINATION})
install(TARGETS ${hairl_tools}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
# train_expert is a tool and also a node of train_expert.launch, which
# roslaunch finds in lib/hairl: it stays there, linked onto PATH.
add_custom_command(TARGET train_expert POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E make_directory
    ${CATKIN_DEVEL_PREFIX}/${CATKIN_GLOBAL_BIN_DESTINATION}
  COMMAND ${CMAKE_COMMAND} -E create_symlink $<TARGET_FILE:train_expert>
    ${CATKIN_DEVEL_PREFIX}/${CATKIN_GLOBAL_BIN_DESTINATION}/train_expert)
install(CODE "execute_process(COMMAND ${CMAKE_COMMAND} -E create_symlink
  \${CMAKE_INSTALL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION}/train_expert
  \${CMAKE_INSTALL_PREFIX}/${CATKIN_GLOBAL_BIN_DESTINATION}/train_expert)")
install(TARGETS hairl_core hairl_learning hairl_ros hairl_runs hairl_viz hairl_bench_demos demo_recorder trainer_node rollout_worker
  sim_node policy_node hairl_bench
  hairl_bench_options hairl_bench_policy hairl_bench_ros hairl_bench_workers sim_demo
  train_expert watch_episodes
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/hairl/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config data launch models
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  find_package(GTest REQUIRED)
  # Where the optional reference data lives (tests skip when it is absent).
  # The workspace links to the repository's files: resolve one to find it.
  get_filename_component(hairl_package_xml
    "${CMAKE_CURRENT_SOURCE_DIR}/package.xml" REALPATH)
  get_filename_component(hairl_repo "${hairl_package_xml}" DIRECTORY)
  set(HAIRL_REFERENCE_DIR "${hairl_repo}/../shared/reference"
      CACHE PATH "Reference data (gym models, HierAIRL demos)")
  set(test_definitions
    HAIRL_MODEL_DIR="${CMAKE_CURRENT_SOURCE_DIR}/models"
    HAIRL_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/test/data"
    HAIRL_REFERENCE_DIR="${HAIRL_REFERENCE_DIR}")

  # Unit tests mirror the library's folders (test/unit/core, sim, nn, rl,
  # il, io, ros, viz; tools for the command lines).
  catkin_add_gtest(test_sim
    test/unit/core/test_random.cpp
    test/unit/core/test_thread_pool.cpp
    test/unit/sim/test_models.cpp
    test/unit/sim/test_tasks.cpp
    test/unit/sim/test_antpush.cpp
    test/unit/sim/test_env.cpp
    test/unit/sim/test_scene.cpp
    test/unit/sim/test_pacer.cpp
    test/unit/ros/test_launch_end.cpp
    test/unit/main.cpp)
  target_link_libraries(test_sim hairl_core hairl_ros)
  target_compile_definitions(test_sim PRIVATE ${test_definitions})

  # The command-line tools, run as the README writes them (minutes: a binary
  # of their own keeps each under the time limit).
  catkin_add_gtest(test_tools test/unit/tools/test_tools.cpp test/unit/main.cpp)
  target_link_libraries(test_tools hairl_core)
  target_compile_definitions(test_tools PRIVATE ${test_definitions})

  catkin_add_gtest(test_learning
    test/unit/core/test_config.cpp
    test/unit/nn/test_policy.cpp
    test/unit/nn/test_optimizer_state.cpp
    test/unit/nn/test_discriminator.cpp
    test/unit/nn/test_posterior.cpp
    test/unit/nn/test_antpush_expert.cpp
    test/unit/rl/test_ppo.cpp
    test/unit/rl/test_segments.cpp
    test/unit/rl/test_slice_job.cpp
    test/unit/rl/test_expert_training.cpp
    test/unit/rl/test_evaluation.cpp
    test/unit/rl/test_policy_runner.cpp
    test/unit/io/test_checkpoint.cpp
    test/unit/io/test_reward_checkpoint.cpp
    test/unit/il/test_progress.cpp
    test/unit/il/test_learned_reward.cpp
    test/unit/il/test_successors.cpp
    test/unit/il/test_discriminator_replay.cpp
    test/unit/il/test_estep.cpp
    test/unit/il/test_trainer_config.cpp
    test/unit/il/test_trainer.cpp
    test/unit/il/test_trainer_runs.cpp
    test/unit/main.cpp)
  target_link_libraries(test_learning hairl_learning)
  target_compile_definitions(test_learning PRIVATE ${test_definitions})
  # A precompiled header serves only targets with the same flags and
  # definitions (-fPIC vs -fPIE, the test paths): each target has its own.
  target_precompile_headers(test_learning PRIVATE <torch/torch.h>)

  catkin_add_gtest(test_viz test/unit/viz/test_render.cpp test/unit/main.cpp)
  target_link_libraries(test_viz hairl_viz)
  target_compile_definitions(test_viz PRIVATE ${test_definitions})

  catkin_add_gtest(test_demos test/unit/ros/test_demo_bag.cpp
  test/unit/ros/test_demo_recording.cpp test/unit/ros/test_bag_poses.cpp
  test/unit/main.cpp)
  target_include_directories(test_demos PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_demos hairl_ros)
  target_compile_definitions(test_demos PRIVATE ${test_definitions}
    HAIRL_IMPORT_TOOL="$<TARGET_FILE:hairl_import>")
  add_dependencies(test_demos hairl_import)

  add_rostest_gtest(test_sim_node test/ros/sim_node.test
    test/ros/test_sim_node.cpp)
  target_include_directories(test_sim_node PRIVATE ${catkin_INCLUDE_DIRS}
    ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(test_sim_node ${catkin_LIBRARIES})
  add_dependencies(test_sim_node sim_node watch_episodes
    ${PROJECT_NAME}_generate_messages_cpp)
  add_rostest(test/ros/sim_node_realtime.test DEPENDENCIES test_sim_node)
  add_rostest(test/ros/sim_node_antpush.test DEPENDENCIES test_sim_node)
  add_rostest(test/ros/sim_node_simtime.test DEPENDENCIES test_sim_node)

  add_rostest_gtest(test_record test/ros/record.test test/ros/test_record.cpp)
  target_include_directories(test_record PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_record hairl_ros ${catkin_LIBRARIES})
  add_dependencies(test_record sim_node policy_node demo_recorder trainer_node
    ${PROJECT_NAME}_generate_messages_cpp)

  add_rostest_gtest(test_trainer_node test/ros/train.test
    test/ros/test_trainer_node.cpp)
  target_include_directories(test_trainer_node PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_trainer_node hairl_ros ${catkin_LIBRARIES})
  target_compile_definitions(test_trainer_node PRIVATE
    HAIRL_TRAIN_TOOL="$<TARGET_FILE:hairl_train>")
  add_dependencies(test_trainer_node trainer_node hairl_train
    ${PROJECT_NAME}_generate_messages_cpp)
  add_rostest_gtest(test_rollout_workers test/ros/workers.test
    test/ros/test_rollout_workers.cpp)
  target_include_directories(test_rollout_workers PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_rollout_workers ${catkin_LIBRARIES})
  target_compile_definitions(test_rollout_workers PRIVATE
    HAIRL_TRAIN_TOOL="$<TARGET_FILE:hairl_train>")
  add_dependencies(test_rollout_workers trainer_node rollout_worker hairl_train
    ${PROJECT_NAME}_generate_messages_cpp)

  add_rostest_gtest(test_rviz test/ros/rviz.test test/ros/test_rviz.cpp)
  target_include_directories(test_rviz PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_rviz ${catkin_LIBRARIES})
  add_dependencies(test_rviz sim_node policy_node)

  add_rostest_gtest(test_policy_node test/ros/deploy.test
    test/ros/test_policy_node.cpp)
  target_include_directories(test_policy_node PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_policy_node hairl_learning ${catkin_LIBRARIES})
  target_precompile_headers(test_policy_node PRIVATE <torch/torch.h>)
  add_dependencies(test_policy_node sim_node policy_node
    ${PROJECT_NAME}_generate_messages_cpp)
endif()
