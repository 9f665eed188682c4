#include "hairl/ros/scene_markers.h"

#include "hairl/core/option_colours.h"

namespace hairl {

visualization_msgs::MarkerArray scene_markers(
    const std::vector<ScenePart>& parts, const SceneMarkerSettings& settings,
    const ros::Time& stamp) {
  using visualization_msgs::Marker;
  visualization_msgs::MarkerArray array;
  array.markers.reserve(parts.size() + 1);
  for (size_t i = 0; i < parts.size(); ++i) {
    const ScenePart& p = parts[i];
    Marker m;
    m.header.frame_id = settings.frame;
    m.header.stamp = stamp;
    m.ns = "geoms";
    m.id = static_cast<int>(i);
    m.action = Marker::ADD;
    m.type = p.shape == PartShape::kBox      ? Marker::CUBE
             : p.shape == PartShape::kSphere ? Marker::SPHERE
                                             : Marker::CYLINDER;
    m.pose.position.x = p.position[0];
    m.pose.position.y = p.position[1];
    m.pose.position.z = p.position[2];
    m.pose.orientation.w = p.orientation[0];
    m.pose.orientation.x = p.orientation[1];
    m.pose.orientation.y = p.orientation[2];
    m.pose.orientation.z = p.orientation[3];
    m.scale.x = p.scale[0];
    m.scale.y = p.scale[1];
    m.scale.z = p.scale[2];
    m.color.r = p.rgba[0];
    m.color.g = p.rgba[1];
    m.color.b = p.rgba[2];
    m.color.a = p.rgba[3];
    if (p.robot && settings.option >= 0) {
      const Colour c = option_colour(settings.option);
      m.color.r = c.r;
      m.color.g = c.g;
      m.color.b = c.b;
    }
    array.markers.push_back(m);
  }
  Marker label;
  label.header.frame_id = settings.frame;
  label.header.stamp = stamp;
  label.ns = "option";
  label.id = 0;
  label.pose.orientation.w = 1.0;
  if (settings.option >= 0) {
    label.action = Marker::ADD;
    label.type = Marker::TEXT_VIEW_FACING;
    label.text = "option " + std::to_string(settings.option);
    label.pose.position.x = settings.label_at[0];
    label.pose.position.y = settings.label_at[1];
    label.pose.position.z = settings.label_at[2];
    label.scale.z = 0.25;  // text height (m)
    const Colour c = option_colour(settings.option);
    label.color.r = c.r;
    label.color.g = c.g;
    label.color.b = c.b;
    label.color.a = 1.0f;
  } else {
    label.action = Marker::DELETE;
  }
  array.markers.push_back(label);
  return array;
}

}  // namespace hairl
