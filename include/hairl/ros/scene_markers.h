// A model's scene (hairl/sim/scene.h) as RViz markers: the geoms, the robot
// in its running option's colour, and a text saying which option runs.
#pragma once

#include <ros/time.h>
#include <visualization_msgs/MarkerArray.h>

#include <array>
#include <string>
#include <vector>

#include "hairl/sim/scene.h"

namespace hairl {

struct SceneMarkerSettings {
  std::string frame = "world";
  int option = -1;  // the running option; -1: none (the model's colours)
  std::array<double, 3> label_at{0, 0, 0};  // where the option's text goes
};

// Markers in namespace "geoms" (id: the part's index) and "option" (id 0,
// deleted when no option runs), all stamped `stamp`.
visualization_msgs::MarkerArray scene_markers(
    const std::vector<ScenePart>& parts, const SceneMarkerSettings& settings,
    const ros::Time& stamp);

}  // namespace hairl
