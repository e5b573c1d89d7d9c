#include "runtime/backends/mujoco_camera.h"

#include <GL/osmesa.h>
#include <dlfcn.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace vrpc::backends {

namespace {

/// The OSMesa functions we call, from libOSMesa loaded when the first camera
/// is made: linked into vrpc, OSMesa (and the LLVM it brings) cost every
/// command ~0.1 s of start-up. Loaded RTLD_GLOBAL, so that MuJoCo finds the
/// GL functions as when it was linked.
struct OsMesa {
  decltype(&OSMesaCreateContextExt) create_context_ext = nullptr;
  decltype(&OSMesaMakeCurrent) make_current = nullptr;
  decltype(&OSMesaDestroyContext) destroy_context = nullptr;
};

const OsMesa& osmesa() {
  static const OsMesa api = [] {
    const char* lib = "libOSMesa.so.8";
    void* h = dlopen(lib, RTLD_NOW | RTLD_GLOBAL);
    if (!h) throw std::runtime_error(std::string("OSMesa: cannot load ") + lib + ": " + dlerror());
    OsMesa a;
    auto get = [&](const char* name, auto& fn) {
      fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(dlsym(h, name));
      if (!fn) throw std::runtime_error(std::string("OSMesa: ") + lib + " has no " + name);
    };
    get("OSMesaCreateContextExt", a.create_context_ext);
    get("OSMesaMakeCurrent", a.make_current);
    get("OSMesaDestroyContext", a.destroy_context);
    return a;
  }();
  return api;
}

}  // namespace

/// The OSMesa context and MuJoCo's rendering state.
struct MujocoCamera::Gl {
  OSMesaContext context = nullptr;
  std::vector<unsigned char> window;  // the context's default buffer (unused: we draw offscreen)
  mjvScene scene;
  mjvOption option;
  mjvCamera camera;
  mjrContext render;

  void make_current() {
    if (!osmesa().make_current(context, window.data(), GL_UNSIGNED_BYTE, 16, 16))
      throw std::runtime_error("OSMesa: cannot make the rendering context current");
  }
};

MujocoCamera::MujocoCamera(const mjModel_* model, const perception::CameraIntrinsics& intrinsics,
                           int hidden_root_body)
    : model_(model), intrinsics_(intrinsics), hidden_root_(hidden_root_body), gl_(new Gl) {
  const mjModel* m = model_;
  if (std::abs(intrinsics.fx - intrinsics.fy) > 1e-6 * intrinsics.fx)
    throw std::runtime_error("rendered camera: fx (" + std::to_string(intrinsics.fx) +
                             ") and fy (" + std::to_string(intrinsics.fy) +
                             ") differ; MuJoCo draws square pixels");
  if (intrinsics.width > m->vis.global.offwidth || intrinsics.height > m->vis.global.offheight)
    throw std::runtime_error("rendered camera: " + std::to_string(intrinsics.width) + "x" +
                             std::to_string(intrinsics.height) +
                             " does not fit the model's offscreen buffer " +
                             std::to_string(m->vis.global.offwidth) + "x" +
                             std::to_string(m->vis.global.offheight));
  gl_->context = osmesa().create_context_ext(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!gl_->context) throw std::runtime_error("OSMesa: cannot create a rendering context");
  gl_->window.assign(16 * 16 * 4, 0);
  gl_->make_current();
  mjv_defaultScene(&gl_->scene);
  mjv_defaultOption(&gl_->option);
  mjv_defaultCamera(&gl_->camera);
  mjr_defaultContext(&gl_->render);
  mjv_makeScene(m, &gl_->scene, 2000);
  mjr_makeContext(m, &gl_->render, mjFONTSCALE_50);
  mjr_setBuffer(mjFB_OFFSCREEN, &gl_->render);
  if (gl_->render.currentBuffer != mjFB_OFFSCREEN)
    throw std::runtime_error("MuJoCo: no offscreen buffer in this rendering context");
  // Every geom group drawn (the object bodies are in their own group).
  for (int g = 0; g < mjNGROUP; ++g) gl_->option.geomgroup[g] = 1;
}

MujocoCamera::~MujocoCamera() {
  if (gl_->context) {
    gl_->make_current();
    mjr_freeContext(&gl_->render);
    mjv_freeScene(&gl_->scene);
    osmesa().destroy_context(gl_->context);
  }
}

MujocoRender MujocoCamera::render(const mjData_* data, const Eigen::Isometry3d& world_from_camera,
                                  bool segmentation) {
  const mjModel* m = model_;
  mjData* d = const_cast<mjData*>(data);  // mjv_updateScene reads it only
  Gl& gl = *gl_;
  gl.make_current();
  const perception::CameraIntrinsics& in = intrinsics_;
  const int w = in.width, h = in.height;

  mjv_updateScene(m, d, &gl.option, nullptr, &gl.camera, mjCAT_STATIC | mjCAT_DYNAMIC, &gl.scene);
  // Leave out the hidden body tree; segment ids index the kept geoms.
  int kept = 0;
  for (int i = 0; i < gl.scene.ngeom; ++i) {
    mjvGeom& g = gl.scene.geoms[i];
    if (hidden_root_ >= 0 && g.objtype == mjOBJ_GEOM &&
        m->body_rootid[m->geom_bodyid[g.objid]] == hidden_root_)
      continue;
    gl.scene.geoms[kept] = g;
    gl.scene.geoms[kept].segid = kept;
    ++kept;
  }
  gl.scene.ngeom = kept;

  // The pinhole as an OpenGL frustum at the near plane.
  const double near = 0.05, far = std::max(20.0, 2 * in.max_range);
  const Eigen::Vector3d pos = world_from_camera.translation();
  const Eigen::Vector3d forward = world_from_camera.linear() * Eigen::Vector3d(0, 0, 1);
  const Eigen::Vector3d up = world_from_camera.linear() * Eigen::Vector3d(0, -1, 0);
  for (mjvGLCamera& c : gl.scene.camera) {
    for (int k = 0; k < 3; ++k) {
      c.pos[k] = static_cast<float>(pos[k]);
      c.forward[k] = static_cast<float>(forward[k]);
      c.up[k] = static_cast<float>(up[k]);
    }
    c.frustum_near = static_cast<float>(near);
    c.frustum_far = static_cast<float>(far);
    c.frustum_top = static_cast<float>(near * in.cy / in.fy);
    c.frustum_bottom = static_cast<float>(-near * (h - in.cy) / in.fy);
    c.frustum_center = static_cast<float>(near * (0.5 * w - in.cx) / in.fx);
  }
  gl.scene.enabletransform = 0;

  const mjrRect viewport{0, 0, w, h};
  MujocoRender out;
  perception::Frame& f = out.frame;
  f.intrinsics = in;
  f.world_from_camera = world_from_camera;
  std::vector<unsigned char> rgb(static_cast<std::size_t>(w) * h * 3);
  std::vector<float> depth(static_cast<std::size_t>(w) * h);
  gl.scene.flags[mjRND_SEGMENT] = 0;
  gl.scene.flags[mjRND_IDCOLOR] = 0;
  gl.scene.flags[mjRND_SHADOW] = shadows_ ? 1 : 0;
  mjr_render(viewport, &gl.scene, &gl.render);
  mjr_readPixels(rgb.data(), depth.data(), viewport, &gl.render);
  // OpenGL rows run bottom-up; the frame's run top-down.
  f.rgb.resize(rgb.size());
  f.depth.resize(depth.size());
  for (int v = 0; v < h; ++v) {
    const int src = h - 1 - v;
    std::copy_n(&rgb[static_cast<std::size_t>(src) * w * 3], w * 3,
                &f.rgb[static_cast<std::size_t>(v) * w * 3]);
    for (int u = 0; u < w; ++u) {
      const double zb = depth[static_cast<std::size_t>(src) * w + u];
      float z = 0;
      if (zb < 1.0) {
        const double lin = near * far / (far - zb * (far - near));
        if (lin >= in.min_range && lin <= in.max_range) z = static_cast<float>(lin);
      }
      f.depth[static_cast<std::size_t>(v) * w + u] = z;
    }
  }
  if (segmentation) {
    gl.scene.flags[mjRND_SEGMENT] = 1;
    gl.scene.flags[mjRND_IDCOLOR] = 1;
    mjr_render(viewport, &gl.scene, &gl.render);
    mjr_readPixels(rgb.data(), nullptr, viewport, &gl.render);
    gl.scene.flags[mjRND_SEGMENT] = 0;
    gl.scene.flags[mjRND_IDCOLOR] = 0;
    out.body.assign(static_cast<std::size_t>(w) * h, -1);
    for (int v = 0; v < h; ++v) {
      const unsigned char* row = &rgb[static_cast<std::size_t>(h - 1 - v) * w * 3];
      for (int u = 0; u < w; ++u) {
        const int id = row[3 * u] + (row[3 * u + 1] << 8) + (row[3 * u + 2] << 16) - 1;
        if (id < 0 || id >= gl.scene.ngeom) continue;
        const mjvGeom& g = gl.scene.geoms[id];
        if (g.objtype == mjOBJ_GEOM) out.body[static_cast<std::size_t>(v) * w + u] =
            m->geom_bodyid[g.objid];
      }
    }
  }
  return out;
}

Eigen::Isometry3d camera_on_base(const Eigen::Isometry3d& world_from_base, double forward,
                                 double up, double pitch) {
  // Optical axes in the base frame: z forward (pitched down), x right, y down.
  Eigen::Matrix3d optical;
  optical.col(0) = Eigen::Vector3d(0, -1, 0);
  optical.col(1) = Eigen::Vector3d(-std::sin(pitch), 0, -std::cos(pitch));
  optical.col(2) = Eigen::Vector3d(std::cos(pitch), 0, -std::sin(pitch));
  Eigen::Isometry3d base_from_camera = Eigen::Isometry3d::Identity();
  base_from_camera.linear() = optical;
  base_from_camera.translation() = Eigen::Vector3d(forward, 0, up);
  return world_from_base * base_from_camera;
}

}  // namespace vrpc::backends
