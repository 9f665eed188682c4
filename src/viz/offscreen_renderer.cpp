#include "hairl/viz/offscreen_renderer.h"

#include <GL/osmesa.h>

#include <algorithm>
#include <stdexcept>

#include "hairl/core/option_colours.h"
#include "hairl/sim/scene.h"

namespace hairl {

constexpr int kMaxSide = 4096;
constexpr int kMaxSceneGeoms = 2000;

struct OffscreenRenderer::Impl {
  const mjModel& model;
  RenderSettings settings;
  OSMesaContext context = nullptr;
  std::vector<uint8_t> window;  // OSMesa's own buffer (the frame is an FBO)
  mjvScene scene;
  mjrContext gl;
  mjvCamera camera;
  mjvOption option;
  std::vector<bool> robot;
  std::vector<uint8_t> upside_down, rgb;

  Impl(const mjModel& m, const RenderSettings& s) : model(m), settings(s) {}
};

OffscreenRenderer::OffscreenRenderer(const mjModel& model,
                                     const RenderSettings& settings)
    : impl_(std::make_unique<Impl>(model, settings)) {
  Impl& r = *impl_;
  if (settings.width < 16 || settings.width > kMaxSide ||
      settings.height < 16 || settings.height > kMaxSide) {
    throw std::runtime_error("frame size " + std::to_string(settings.width) +
                             "x" + std::to_string(settings.height) +
                             " is out of range; expected 16 to " +
                             std::to_string(kMaxSide) + " pixels a side");
  }
  mjv_defaultCamera(&r.camera);
  if (settings.camera == "track") {
    r.camera.type = mjCAMERA_TRACKING;
    r.camera.trackbodyid = robot_body(model);
    r.camera.distance = 4.0;
    r.camera.elevation = -15.0;
  } else if (settings.camera == "top") {
    r.camera.type = mjCAMERA_FREE;
    std::copy_n(model.stat.center, 3, r.camera.lookat);
    r.camera.distance = 1.6 * model.stat.extent;
    r.camera.elevation = -90.0;
    r.camera.azimuth = 90.0;
  } else {
    const int id = mj_name2id(&model, mjOBJ_CAMERA, settings.camera.c_str());
    if (id < 0) {
      std::string names;
      for (int c = 0; c < model.ncam; ++c) {
        names += std::string(", ") + mj_id2name(&model, mjOBJ_CAMERA, c);
      }
      throw std::runtime_error("camera '" + settings.camera +
                               "' is not in the model; expected track, top" +
                               names);
    }
    r.camera.type = mjCAMERA_FIXED;
    r.camera.fixedcamid = id;
  }
  r.context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 8, nullptr);
  if (r.context == nullptr) {
    throw std::runtime_error("cannot create an OSMesa context");
  }
  r.window.resize(4);
  if (!OSMesaMakeCurrent(r.context, r.window.data(), GL_UNSIGNED_BYTE, 1, 1)) {
    OSMesaDestroyContext(r.context);
    throw std::runtime_error("cannot make the OSMesa context current");
  }
  // The offscreen buffer's size is the model's; a copy asks for ours.
  mjModel sized = model;
  sized.vis.global.offwidth = settings.width;
  sized.vis.global.offheight = settings.height;
  mjv_defaultScene(&r.scene);
  mjv_makeScene(&model, &r.scene, kMaxSceneGeoms);
  // Shadows and reflections would double the time per frame.
  r.scene.flags[mjRND_SHADOW] = 0;
  r.scene.flags[mjRND_REFLECTION] = 0;
  mjr_defaultContext(&r.gl);
  mjr_makeContext(&sized, &r.gl, mjFONTSCALE_150);
  mjr_setBuffer(mjFB_OFFSCREEN, &r.gl);
  mjv_defaultOption(&r.option);
  r.robot = robot_geoms(model);
  r.upside_down.resize(3 * settings.width * settings.height);
  r.rgb.resize(r.upside_down.size());
}

OffscreenRenderer::~OffscreenRenderer() {
  Impl& r = *impl_;
  OSMesaMakeCurrent(r.context, r.window.data(), GL_UNSIGNED_BYTE, 1, 1);
  mjr_freeContext(&r.gl);
  mjv_freeScene(&r.scene);
  OSMesaDestroyContext(r.context);
}

int OffscreenRenderer::width() const { return impl_->settings.width; }
int OffscreenRenderer::height() const { return impl_->settings.height; }

const std::vector<uint8_t>& OffscreenRenderer::render(const mjData& data,
                                                      const FrameLabel& label) {
  Impl& r = *impl_;
  OSMesaMakeCurrent(r.context, r.window.data(), GL_UNSIGNED_BYTE, 1, 1);
  mjv_updateScene(&r.model, const_cast<mjData*>(&data), &r.option, nullptr,
                  &r.camera, mjCAT_ALL, &r.scene);
  if (label.option >= 0) {
    const Colour c = option_colour(label.option);
    for (int i = 0; i < r.scene.ngeom; ++i) {
      mjvGeom& g = r.scene.geoms[i];
      if (g.objtype == mjOBJ_GEOM && g.objid >= 0 && r.robot[g.objid]) {
        g.rgba[0] = c.r;
        g.rgba[1] = c.g;
        g.rgba[2] = c.b;
      }
    }
  }
  const mjrRect viewport{0, 0, r.settings.width, r.settings.height};
  mjr_render(viewport, &r.scene, &r.gl);
  if (!label.text.empty()) {
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, label.text.c_str(),
                nullptr, &r.gl);
  }
  mjr_readPixels(r.upside_down.data(), nullptr, viewport, &r.gl);
  // OpenGL's rows start at the bottom.
  const size_t row = 3 * static_cast<size_t>(r.settings.width);
  for (int y = 0; y < r.settings.height; ++y) {
    std::copy_n(r.upside_down.data() + (r.settings.height - 1 - y) * row, row,
                r.rgb.data() + y * row);
  }
  return r.rgb;
}

}  // namespace hairl
