// AntPush (the H-AIRL authors' AntPush-v0, HIRO's Push maze): the ant must
// walk left, up, push the movable block right out of the way and walk up
// into the room with the goal (0, 19). As ant_maze_env.py and maze_env.py
// define it: observation qpos[:15], qvel[:14], the 5 x 5 x 3 top-down view,
// t * 0.001 and the goal (107); reward the decrease of the distance to the
// next sub-goal, +100 at the goal, minus 5e-3 |a|^2; terminated at the goal
// or when the torso's z leaves (0.3, 1.0). The reward's sub-goal index and
// the step count live in mjData's userdata, so an Env's state holds them.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "maze_ant.h"
#include "tasks.h"

namespace hairl {

namespace {
using maze_ant::kQpos;
using maze_ant::kQvel;
using maze_ant::planar_distance;
constexpr double kStartSpread = 2.0;   // around the start sub-goal
constexpr double kSwitchRadius = 3.5;  // sub-goal reached
constexpr double kGoalRadius = 4.0;    // final goal reached
constexpr double kGoalReward = 100.0;
constexpr double kControlCost = 5e-3;
constexpr double kMinHeight = 0.3, kMaxHeight = 1.0;
constexpr double kTimeScale = 0.001;
// available_sub_goals; the last one is the goal the observation ends with.
constexpr double kSubGoals[5][2] = {
    {0.0, 0.0}, {-8.0, 0.0}, {-8.0, 8.0}, {0.0, 8.0}, {0.0, 19.0}};
constexpr int kFinalGoal = 4;
constexpr int kStartGoals = 3;  // reset draws current_goal in 0..2
// The Push map, rows i top to bottom; 'r' the robot, 'm' the movable block.
constexpr char kMap[5][6] = {"11111", "10r11", "10m01", "11011", "11111"};
constexpr double kScaling = 8.0;
constexpr double kRobotX = 2 * kScaling, kRobotY = 1 * kScaling;
constexpr int kView = 5, kChannels = 3;  // walls, chasms, movable blocks
constexpr int kWalls = 0, kBlocks = 2;
constexpr int kViewSize = kView * kView * kChannels;
constexpr int kObservationSize = kQpos + kQvel + kViewSize + 1 + 2;
constexpr int kSubGoalSlot = 0, kTimeSlot = 1;  // userdata

// Python's x % 1.0 (fmod, then moved into [0, 1) as CPython does).
double python_fraction(double x) {
  double fraction = std::fmod(x, 1.0);
  if (fraction < 0.0) fraction += 1.0;
  return fraction;
}

// maze_env.py's update_view: adds the unit cell at (x, y), relative to the
// robot, to the view with its fractional spill-over into the neighbours.
// Python's int() truncates toward zero while % rounds toward minus
// infinity; the two are kept as the Python has them.
void update_view(double x, double y, int channel, double* view) {
  const double row_position = 2 + (y + kScaling / 2) / kScaling;
  const double col_position = 2 + (x + kScaling / 2) / kScaling;
  const int row = static_cast<int>(row_position);
  const int col = static_cast<int>(col_position);
  const double rf = python_fraction(row_position);
  const double cf = python_fraction(col_position);
  const double row_weight[3] = {
      std::max(0.0, 0.5 - rf),
      std::min(1.0, rf + 0.5) - std::max(0.0, rf - 0.5),
      std::max(0.0, rf - 0.5)};
  const double col_weight[3] = {
      std::max(0.0, 0.5 - cf),
      std::min(1.0, cf + 0.5) - std::max(0.0, cf - 0.5),
      std::max(0.0, cf - 0.5)};
  for (int dr = -1; dr <= 1; ++dr) {
    for (int dc = -1; dc <= 1; ++dc) {
      const int r = row + dr, c = col + dc;
      if (r < 0 || r >= kView || c < 0 || c >= kView) continue;
      view[(r * kView + c) * kChannels + channel] +=
          row_weight[dr + 1] * col_weight[dc + 1];
    }
  }
}

class AntPush : public Task {
 public:
  std::string name() const override { return "antpush"; }
  std::string model_file() const override { return "antpush.xml"; }
  int frame_skip() const override { return 5; }
  bool has_goal() const override { return true; }
  // The composed expert's stages (antpush_stage).
  int stages() const override { return kAntPushStages; }
  int stage(const double* observation, int previous) const override {
    return antpush_stage(observation, previous);
  }

  void check_model(const mjModel& model) const override {
    const int block = mj_name2id(&model, mjOBJ_BODY, "movable_2_2");
    if (block != kBlock || model.nq != kQpos + 2 || model.nv != kQvel + 2 ||
        model.nu != maze_ant::kActions || model.jnt_type[0] != mjJNT_FREE ||
        model.nuserdata < 2) {
      throw std::invalid_argument(
          "antpush needs the ant (a free joint first, 8 actuators) and then "
          "the body movable_2_2 on two slide joints (nq = 17, nv = 16) and "
          "nuserdata >= 2; this model has nq = " +
          std::to_string(model.nq) + ", nv = " + std::to_string(model.nv) +
          ", nu = " + std::to_string(model.nu) +
          ", nuserdata = " + std::to_string(model.nuserdata) +
          (block < 0 ? ", no body movable_2_2"
           : block != kBlock
               ? ", movable_2_2 is body " + std::to_string(block) +
                     " (expected " + std::to_string(kBlock) + ")"
               : std::string()));
    }
  }

  int observation_size(const mjModel&) const override {
    return kObservationSize;
  }

  // ant.py's reset_model (noise on the ant's own dofs, the block at rest),
  // then AntPushEnv_v0.reset: a start sub-goal in 0..2 and the ant placed
  // within +-2 of it in x and y.
  void randomize_initial_state(const mjModel&, mjData& data,
                               Rng& rng) const override {
    maze_ant::randomize(data, rng);
    const int start = std::min(kStartGoals - 1,
                               static_cast<int>(rng.uniform(0.0, kStartGoals)));
    data.qpos[0] =
        kSubGoals[start][0] + rng.uniform(-kStartSpread, kStartSpread);
    data.qpos[1] =
        kSubGoals[start][1] + rng.uniform(-kStartSpread, kStartSpread);
    data.userdata[kSubGoalSlot] = start;
    data.userdata[kTimeSlot] = 0;
  }

  void observe(const mjModel&, const mjData& data,
               double* observation) const override {
    observation = std::copy(data.qpos, data.qpos + kQpos, observation);
    observation = std::copy(data.qvel, data.qvel + kQvel, observation);
    std::fill(observation, observation + kViewSize, 0.0);
    // The view reads body positions (xpos) as the Python's get_body_com
    // does: as the last physics step left them.
    const double robot_x = data.xpos[3 * kTorso];
    const double robot_y = data.xpos[3 * kTorso + 1];
    for (int i = 0; i < kView; ++i) {
      for (int j = 0; j < kView; ++j) {
        if (kMap[i][j] != '1') continue;
        update_view(j * kScaling - kRobotX - robot_x,
                    i * kScaling - kRobotY - robot_y, kWalls, observation);
      }
    }
    update_view(data.xpos[3 * kBlock] - robot_x,
                data.xpos[3 * kBlock + 1] - robot_y, kBlocks, observation);
    observation += kViewSize;
    *observation++ = data.userdata[kTimeSlot] * kTimeScale;
    *observation++ = kSubGoals[kFinalGoal][0];
    *observation = kSubGoals[kFinalGoal][1];
  }

  // The distance to the sub-goal the reward measures progress to.
  double progress(const mjModel&, const mjData& data) const override {
    return planar_distance(data.qpos, target(data));
  }

  StepOutcome outcome(const mjModel&, mjData& data, double distance_before,
                      const double* action, double) const override {
    const double* goal = target(data);
    int current = static_cast<int>(data.userdata[kSubGoalSlot]);
    if (current < kFinalGoal - 1 &&
        planar_distance(data.qpos, goal) < kSwitchRadius) {
      ++current;
    }
    const bool reached =
        planar_distance(data.qpos, kSubGoals[kFinalGoal]) < kGoalRadius;
    // Summed as the Python sums it: forward reward, then control cost.
    double forward = reached ? kGoalReward : 0.0;
    forward += distance_before - planar_distance(data.qpos, goal);
    data.userdata[kSubGoalSlot] = current;
    data.userdata[kTimeSlot] += 1;
    StepOutcome outcome;
    outcome.reward = forward + -kControlCost * maze_ant::action_squared(action);
    // The Python has no finiteness check (a NaN state would run on): here
    // it ends the episode, as Ant's does.
    outcome.terminated =
        reached || !maze_ant::upright(data, kMinHeight, kMaxHeight);
    outcome.success = reached;
    return outcome;
  }

 private:
  static constexpr int kTorso = 1;   // body id of the torso
  static constexpr int kBlock = 14;  // movable_2_2, after the ant's 13
  static const double* target(const mjData& data) {
    return kSubGoals[static_cast<int>(data.userdata[kSubGoalSlot]) + 1];
  }
};
}  // namespace

std::unique_ptr<Task> make_antpush(const TaskOptions&) {
  return std::make_unique<AntPush>();
}

namespace {
// The composed expert's stages: walk left to (-8, 0), walk up to (-8, 8),
// push the block right by walking along y = 8 (toward a point a few metres
// ahead: a fixed far target lets the ant drift below the block and into
// the start room) until the block has cleared the left part of the
// corridor, then walk up along that part to the goal. The block, held
// between two walls once it moves, slides slowly: pushing it only as far
// as the ant needs shortens the longest stage.
constexpr double kLeft[2] = {-8.0, 0.0}, kUp[2] = {-8.0, 8.0};
constexpr double kGoal[2] = {-2.2, 19.0};  // within 4 of (0, 19) on the way
constexpr double kPushLine = 8.0;          // the block's centre line
constexpr double kPushLookahead = 3.0;     // metres ahead of the ant on it
constexpr double kLeftCorridor = -4.0;     // x below: the left column
constexpr double kTopRow = 7.5;  // y above: in line with the block's centre
constexpr double kBlockCleared = 3.5;  // block x above: the corridor's left
constexpr double kGoalRoom = 12.0;     // y above: past the block's row

// The block's x from the observation's top-down view: the centroid of its
// channel is exact (a unit cell spread over at most 2 x 2 view cells), and
// column c of the view is c - 2 cells of 8 m right of the ant.
double observed_block_x(const double* observation) {
  const double* view = observation + kQpos + kQvel;
  double mass = 0.0, column = 0.0;
  for (int r = 0; r < kView; ++r) {
    for (int c = 0; c < kView; ++c) {
      const double w = view[(r * kView + c) * kChannels + kBlocks];
      mass += w;
      column += c * w;
    }
  }
  if (mass <= 0.0) return INFINITY;  // out of sight: far away
  return observation[0] + (column / mass - 2.0) * kScaling;
}
}  // namespace

int antpush_stage(const double* observation, int previous_stage) {
  const double x = observation[0], y = observation[1];
  int stage = 0;
  if (y >= kGoalRoom ||
      (y >= kTopRow && observed_block_x(observation) >= kBlockCleared)) {
    stage = 3;
  } else if (y >= kTopRow) {
    stage = 2;
  } else if (x <= kLeftCorridor) {
    stage = 1;
  }
  const bool continuing =
      previous_stage >= 0 && previous_stage < kAntPushStages;
  return continuing ? std::max(stage, previous_stage) : stage;
}

void antpush_waypoint(int stage, const double* observation, double* waypoint) {
  switch (stage) {
    case 0:
      std::copy(kLeft, kLeft + 2, waypoint);
      return;
    case 1:
      std::copy(kUp, kUp + 2, waypoint);
      return;
    case 2:
      waypoint[0] = observation[0] + kPushLookahead;
      waypoint[1] = kPushLine;
      return;
    case 3:
      std::copy(kGoal, kGoal + 2, waypoint);
      return;
  }
  throw std::invalid_argument("antpush stage " + std::to_string(stage) +
                              " does not exist; expected 0 to " +
                              std::to_string(kAntPushStages - 1));
}

}  // namespace hairl
