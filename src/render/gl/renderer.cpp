#include "hexaglide/render/renderer.hpp"

#include <cstring>
#include <optional>
#include <string>

#include "gl/gl_api.hpp"
#include "gl/osmesa_context.hpp"
#include "gl/scene_detail.hpp"
#include "pictures/ball_pictures_detail.hpp"
#include "pictures/certify_map_detail.hpp"
#include "pictures/path_picture_detail.hpp"
#include "pictures/plot_detail.hpp"
#include "pictures/robot_panels_detail.hpp"
#include "pictures/stacked_bars_detail.hpp"
#include "pictures/workspace_picture_detail.hpp"

namespace hexaglide::render {

namespace {

constexpr const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec3 a_colour;
uniform mat4 u_mvp;
out vec3 v_position;
out vec3 v_normal;
out vec3 v_colour;
void main() {
  v_position = a_position;
  v_normal = a_normal;
  v_colour = a_colour;
  gl_Position = u_mvp * vec4(a_position, 1.0);
}
)";

// Blinn-Phong with a key and a fill light; a zero normal marks unlit geometry (grid, 2-D).
constexpr const char* kFragmentShader = R"(#version 330 core
in vec3 v_position;
in vec3 v_normal;
in vec3 v_colour;
uniform int u_orthographic;
uniform vec3 u_eye;
uniform vec3 u_view_direction;
uniform vec3 u_key;
uniform vec3 u_fill;
uniform float u_ambient;
uniform float u_key_strength;
uniform float u_fill_strength;
uniform float u_specular;
out vec4 frag_colour;
void main() {
  float len = length(v_normal);
  if (len < 0.5) { frag_colour = vec4(v_colour, 1.0); return; }
  vec3 n = v_normal / len;
  vec3 v = u_orthographic == 1 ? -u_view_direction : normalize(u_eye - v_position);
  if (dot(n, v) < 0.0) n = -n;
  float diffuse = u_ambient + u_key_strength * max(dot(n, u_key), 0.0)
                + u_fill_strength * max(dot(n, u_fill), 0.0);
  vec3 h = normalize(u_key + v);
  float spec = u_specular * pow(max(dot(n, h), 0.0), 48.0);
  frag_colour = vec4(min(v_colour * diffuse + vec3(spec), vec3(1.0)), 1.0);
}
)";

/// Pixels (x right, y down, from the top-left corner) to clip space, for 2-D drawing.
Eigen::Matrix4d pixels_to_clip(int width, int height) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(0, 0) = 2.0 / width;
  m(0, 3) = -1.0;
  m(1, 1) = -2.0 / height;
  m(1, 3) = 1.0;
  return m;
}

}  // namespace

struct Renderer::Impl {
  int width;
  int height;
  int samples;
  detail::OsMesaContext context;
  detail::GlApi gl;
  GLuint program = 0, vao = 0, vbo = 0;
  GLuint msaa_fbo = 0, msaa_colour = 0, msaa_depth = 0, resolve_fbo = 0, resolve_colour = 0;
  GLint u_mvp = -1, u_orthographic = -1, u_eye = -1, u_view_direction = -1, u_key = -1, u_fill = -1, u_ambient = -1,
        u_key_strength = -1, u_fill_strength = -1, u_specular = -1;
  detail::TextPainter text;
  detail::Mesh mesh, mesh2;
  std::vector<std::uint8_t> readback;

  Impl(int w, int h, int s) : width(w), height(h), samples(s) {
    context.make_current();
    load_functions();
    create_program();
    create_buffers();
  }

  ~Impl() {
    try {
      context.make_current();
      gl.DeleteFramebuffers(1, &msaa_fbo);
      gl.DeleteFramebuffers(1, &resolve_fbo);
      GLuint rbs[3] = {msaa_colour, msaa_depth, resolve_colour};
      gl.DeleteRenderbuffers(3, rbs);
      gl.DeleteBuffers(1, &vbo);
      gl.DeleteVertexArrays(1, &vao);
      gl.DeleteProgram(program);
      context.release();
    } catch (...) {
    }
  }

  void load_functions() {
#define HEXAGLIDE_GL_LOAD(type, name)                         \
  gl.name = reinterpret_cast<type>(context.proc("gl" #name)); \
  if (gl.name == nullptr) throw RenderError("OpenGL function gl" #name " is missing");
    HEXAGLIDE_GL_FUNCTIONS(HEXAGLIDE_GL_LOAD)
#undef HEXAGLIDE_GL_LOAD
    GLint major = 0, minor = 0;
    gl.GetIntegerv(GL_MAJOR_VERSION, &major);
    gl.GetIntegerv(GL_MINOR_VERSION, &minor);
    if (major * 10 + minor < 45)
      throw RenderError("OpenGL 4.5 is needed, the driver offers " + std::to_string(major) + "." +
                        std::to_string(minor));
  }

  GLuint compile(GLenum type, const char* source) {
    const GLuint shader = gl.CreateShader(type);
    gl.ShaderSource(shader, 1, &source, nullptr);
    gl.CompileShader(shader);
    GLint ok = 0;
    gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      char log[2048] = {};
      gl.GetShaderInfoLog(shader, sizeof log, nullptr, log);
      gl.DeleteShader(shader);
      throw RenderError(std::string("shader compilation failed: ") + log);
    }
    return shader;
  }

  void create_program() {
    const GLuint vs = compile(GL_VERTEX_SHADER, kVertexShader);
    const GLuint fs = compile(GL_FRAGMENT_SHADER, kFragmentShader);
    program = gl.CreateProgram();
    gl.AttachShader(program, vs);
    gl.AttachShader(program, fs);
    gl.LinkProgram(program);
    gl.DeleteShader(vs);
    gl.DeleteShader(fs);
    GLint ok = 0;
    gl.GetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
      char log[2048] = {};
      gl.GetProgramInfoLog(program, sizeof log, nullptr, log);
      throw RenderError(std::string("shader link failed: ") + log);
    }
    const auto loc = [&](const char* name) { return gl.GetUniformLocation(program, name); };
    u_mvp = loc("u_mvp");
    u_orthographic = loc("u_orthographic");
    u_eye = loc("u_eye");
    u_view_direction = loc("u_view_direction");
    u_key = loc("u_key");
    u_fill = loc("u_fill");
    u_ambient = loc("u_ambient");
    u_key_strength = loc("u_key_strength");
    u_fill_strength = loc("u_fill_strength");
    u_specular = loc("u_specular");
  }

  void create_buffers() {
    gl.GenVertexArrays(1, &vao);
    gl.BindVertexArray(vao);
    gl.GenBuffers(1, &vbo);
    gl.BindBuffer(GL_ARRAY_BUFFER, vbo);
    const auto stride = static_cast<GLsizei>(sizeof(detail::Vertex));
    gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride,
                           reinterpret_cast<void*>(offsetof(detail::Vertex, position)));
    gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(detail::Vertex, normal)));
    gl.VertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(detail::Vertex, colour)));
    for (GLuint a = 0; a < 3; ++a) gl.EnableVertexAttribArray(a);

    GLint max_samples = 0, max_size = 0;
    gl.GetIntegerv(GL_MAX_SAMPLES, &max_samples);
    gl.GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
    if (samples > max_samples)
      throw RenderError("the driver offers at most " + std::to_string(max_samples) + " samples, asked " +
                        std::to_string(samples));
    if (width > max_size || height > max_size)
      throw RenderError("the driver's largest picture is " + std::to_string(max_size) + " pixels a side");
    while (gl.GetError() != GL_NO_ERROR) {
    }

    GLuint rbs[3];
    gl.GenRenderbuffers(3, rbs);
    msaa_colour = rbs[0];
    msaa_depth = rbs[1];
    resolve_colour = rbs[2];
    gl.BindRenderbuffer(GL_RENDERBUFFER, msaa_colour);
    gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
    gl.BindRenderbuffer(GL_RENDERBUFFER, msaa_depth);
    gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
    gl.BindRenderbuffer(GL_RENDERBUFFER, resolve_colour);
    gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, 0, GL_RGBA8, width, height);
    if (gl.GetError() != GL_NO_ERROR)
      throw RenderError("not enough memory for a " + std::to_string(width) + " x " + std::to_string(height) +
                        " picture with " + std::to_string(samples) + " samples");

    gl.GenFramebuffers(1, &msaa_fbo);
    gl.BindFramebuffer(GL_FRAMEBUFFER, msaa_fbo);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaa_colour);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, msaa_depth);
    if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw RenderError("the driver rejects the multisampled framebuffer");
    gl.GenFramebuffers(1, &resolve_fbo);
    gl.BindFramebuffer(GL_FRAMEBUFFER, resolve_fbo);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolve_colour);
    if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw RenderError("the driver rejects the resolve framebuffer");
    readback.resize(static_cast<std::size_t>(width) * height * 4);
  }

  void begin(Rgb background) {
    context.make_current();
    gl.BindFramebuffer(GL_FRAMEBUFFER, msaa_fbo);
    gl.Viewport(0, 0, width, height);
    gl.Disable(GL_SCISSOR_TEST);
    gl.ClearColor(background.r / 255.0f, background.g / 255.0f, background.b / 255.0f, 1.0f);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.UseProgram(program);
    gl.BindVertexArray(vao);
    gl.BindBuffer(GL_ARRAY_BUFFER, vbo);
  }

  /// Draws `m` into the viewport (pixels, origin top-left) with the matrix and lights given.
  void draw(const detail::Mesh& m, const Eigen::Matrix4d& mvp, const detail::Lighting& light, bool orthographic,
            const Eigen::Vector3d& eye, const Eigen::Vector3d& view_direction, int vx, int vy, int vw, int vh,
            bool depth, const int* scissor = nullptr) {
    if (m.size() == 0) return;
    gl.Viewport(vx, height - vy - vh, vw, vh);
    if (scissor != nullptr) {
      gl.Enable(GL_SCISSOR_TEST);
      gl.Scissor(scissor[0], height - scissor[1] - scissor[3], scissor[2], scissor[3]);
    } else {
      gl.Disable(GL_SCISSOR_TEST);
    }
    if (depth) {
      gl.Enable(GL_DEPTH_TEST);
      gl.DepthFunc(GL_LEQUAL);
    } else {
      gl.Disable(GL_DEPTH_TEST);
    }
    const Eigen::Matrix4f mvp_f = mvp.cast<float>();
    gl.UniformMatrix4fv(u_mvp, 1, GL_FALSE, mvp_f.data());
    const auto vec = [&](GLint location, const Eigen::Vector3d& v) {
      const float f[3] = {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
      gl.Uniform3fv(location, 1, f);
    };
    gl.Uniform1i(u_orthographic, orthographic ? 1 : 0);
    vec(u_eye, eye);
    vec(u_view_direction, view_direction);
    vec(u_key, light.key);
    vec(u_fill, light.fill);
    gl.Uniform1f(u_ambient, static_cast<float>(light.ambient));
    gl.Uniform1f(u_key_strength, static_cast<float>(light.key_strength));
    gl.Uniform1f(u_fill_strength, static_cast<float>(light.fill_strength));
    gl.Uniform1f(u_specular, static_cast<float>(light.specular));
    gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.size() * sizeof(detail::Vertex)), m.vertices().data(),
                  GL_STREAM_DRAW);
    gl.DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(m.size()));
  }

  /// Resolves the samples and reads the picture back, top row first.
  Image finish() {
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo);
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo);
    gl.BlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo);
    gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl.ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, readback.data());
    const GLenum error = gl.GetError();
    if (error != GL_NO_ERROR) throw RenderError("OpenGL error " + std::to_string(error) + " while drawing");
    Image image;
    image.width = width;
    image.height = height;
    image.pixels.resize(static_cast<std::size_t>(width) * height * 3);
    for (int y = 0; y < height; ++y) {
      const std::uint8_t* src = &readback[static_cast<std::size_t>(height - 1 - y) * width * 4];
      std::uint8_t* dst = &image.pixels[static_cast<std::size_t>(y) * width * 3];
      for (int x = 0; x < width; ++x) {
        dst[3 * x] = src[4 * x];
        dst[3 * x + 1] = src[4 * x + 1];
        dst[3 * x + 2] = src[4 * x + 2];
      }
    }
    return image;
  }

  /// Clears colour and depth inside box = {x, y, width, height} (pixels, origin top-left).
  void clear_region(const int box[4], Rgb colour) {
    gl.Enable(GL_SCISSOR_TEST);
    gl.Scissor(box[0], height - box[1] - box[3], box[2], box[3]);
    gl.ClearColor(colour.r / 255.0f, colour.g / 255.0f, colour.b / 255.0f, 1.0f);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.Disable(GL_SCISSOR_TEST);
  }

  /// The robot at pose q seen in `view`, with the ball of `ball` when it is given.
  Image robot_picture(const Robot& robot, const Pose& q, const IkResult& ik, View view, const SceneOptions& options,
                      const BallScene* ball) {
    const Camera cam = make_camera(robot, view, width, height);
    mesh.clear();
    detail::build_robot_mesh(robot, q, ik, options, mesh);
    if (ball != nullptr) detail::add_ball_mesh(robot, q, *ball, mesh);
    begin(palette().background);
    draw(mesh, cam.projection_matrix * cam.view_matrix, detail::lighting_for(cam), view == View::plan, cam.eye_W,
         cam.view_direction_W, cam.viewport_x, cam.viewport_y, cam.viewport_width, cam.viewport_height, true);
    std::optional<Camera> inset;
    if (ball != nullptr) {
      // The same scene again, close up, in a corner: the ball is small in the whole robot.
      inset = detail::ball_inset_camera(robot, q, width, height);
      const int box[4] = {inset->viewport_x, inset->viewport_y, inset->viewport_width, inset->viewport_height};
      clear_region(box, detail::kInsetBackground);
      draw(mesh, inset->projection_matrix * inset->view_matrix, detail::lighting_for(*inset), false, inset->eye_W,
           inset->view_direction_W, box[0], box[1], box[2], box[3], true, box);
      gl.Disable(GL_SCISSOR_TEST);  // the resolve blit in finish() obeys the scissor too
    }
    Image image = finish();
    detail::annotate_robot(image, text, cam, robot, q, ik, options);
    if (inset) detail::frame_ball_inset(image, text, *inset);
    return image;
  }

  /// A 2-D picture: `mesh` (grids, boxes) under `mesh2` (curves), in pixel coordinates.
  Image render_flat() {
    const Eigen::Matrix4d m = pixels_to_clip(width, height);
    const detail::Lighting none;
    const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
    begin(Rgb{255, 255, 255});
    draw(mesh, m, none, true, zero, zero, 0, 0, width, height, false);
    // Data ranges are taken from the data, so curves need no clipping to the box.
    draw(mesh2, m, none, true, zero, zero, 0, 0, width, height, false);
    return finish();
  }
};

namespace {

int checked_size(int v, const char* what) {
  if (v < 16 || v > Renderer::kMaxSize)
    throw RenderError(std::string("picture ") + what + " " + std::to_string(v) + " is outside [16, " +
                      std::to_string(Renderer::kMaxSize) + "]");
  return v;
}

int checked_samples(int s) {
  if (s != 1 && s != 2 && s != 4 && s != 8) throw RenderError("samples must be 1, 2, 4 or 8, not " + std::to_string(s));
  return s;
}

}  // namespace

Renderer::Renderer(int width, int height, int samples)
    : impl_(std::make_unique<Impl>(checked_size(width, "width"), checked_size(height, "height"),
                                   checked_samples(samples))) {}

Renderer::~Renderer() = default;

int Renderer::width() const { return impl_->width; }
int Renderer::height() const { return impl_->height; }

Camera Renderer::camera(const Robot& robot, View view) const {
  return make_camera(robot, view, impl_->width, impl_->height);
}

Image Renderer::draw_robot(const Robot& robot, const Pose& q, const IkResult& ik, View view,
                           const SceneOptions& options) {
  return impl_->robot_picture(robot, q, ik, view, options, nullptr);
}

Image Renderer::draw_robot_panels(const Robot& robot, const RobotPanels& figure) {
  Impl& r = *impl_;
  const detail::PanelsLayout layout = detail::panels_layout(figure, r.width, r.height);
  const Camera cam = make_camera(robot, View::perspective, r.width, r.height);
  SceneOptions scene;
  scene.caption = false;
  scene.legend = false;
  Image out(r.width, r.height, palette().background);
  for (std::size_t k = 0; k < figure.panels.size(); ++k) {
    const RobotPanel& panel = figure.panels[k];
    r.mesh.clear();
    detail::build_robot_mesh(robot, panel.pose, panel.ik, scene, r.mesh);
    r.begin(palette().background);
    r.draw(r.mesh, cam.projection_matrix * cam.view_matrix, detail::lighting_for(cam), false, cam.eye_W,
           cam.view_direction_W, cam.viewport_x, cam.viewport_y, cam.viewport_width, cam.viewport_height, true);
    const Image full = r.finish();
    // The 3-D viewport only (no title or caption band), into the panel's cell under its label.
    Image view(cam.viewport_width, cam.viewport_height);
    for (int y = 0; y < view.height; ++y)
      for (int x = 0; x < view.width; ++x) view.set(x, y, full.at(cam.viewport_x + x, cam.viewport_y + y));
    const int column = static_cast<int>(k) % layout.columns, row = static_cast<int>(k) / layout.columns;
    detail::paste_scaled(out, view, column * layout.cell_width,
                         layout.header + row * layout.cell_height + layout.label_height, layout.cell_width,
                         layout.cell_height - layout.label_height);
  }
  detail::annotate_robot_panels(out, r.text, figure, layout);
  return out;
}

Image Renderer::draw_plot(const Plot& plot) {
  Impl& r = *impl_;
  const PlotFrame frame = make_plot_frame(plot, r.width, r.height);
  r.mesh.clear();
  r.mesh2.clear();
  detail::build_plot_mesh(plot, frame, r.mesh, r.mesh2);
  Image image = r.render_flat();
  detail::annotate_plot(image, r.text, plot, frame);
  return image;
}

Image Renderer::draw_plot_beside_bars(const PlotBesideBars& figure) {
  Impl& r = *impl_;
  const PlotFrame frame = detail::plot_beside_bars_frame(figure, r.width, r.height);
  r.mesh.clear();
  r.mesh2.clear();
  detail::build_plot_mesh(figure.plot, frame, r.mesh, r.mesh2);
  Image image = r.render_flat();
  detail::annotate_plot(image, r.text, figure.plot, frame);
  detail::draw_stacked_bars(image, r.text, figure.bars, frame);
  return image;
}

Image Renderer::draw_workspace(const Robot& robot, const WorkspacePicture& picture) {
  Impl& r = *impl_;
  const detail::WorkspaceLayout layout = detail::workspace_layout(picture, r.width, r.height);
  const Camera cam = detail::workspace_camera(robot, layout, r.height);
  SceneOptions scene;  // the robot without its own captions: the picture has its own
  scene.caption = false;
  scene.leg_labels = false;
  scene.legend = false;
  r.mesh.clear();
  r.mesh2.clear();
  detail::build_robot_mesh(robot, picture.pose, picture.ik, scene, r.mesh);
  detail::build_workspace_solid(picture, r.mesh);
  detail::build_section_panels(picture, layout, r.mesh2);
  r.begin(palette().background);
  r.draw(r.mesh, cam.projection_matrix * cam.view_matrix, detail::lighting_for(cam), false, cam.eye_W,
         cam.view_direction_W, cam.viewport_x, cam.viewport_y, cam.viewport_width, cam.viewport_height, true);
  const detail::Lighting none;
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  r.draw(r.mesh2, pixels_to_clip(r.width, r.height), none, true, zero, zero, 0, 0, r.width, r.height, false);
  Image image = r.finish();
  detail::annotate_workspace(image, r.text, robot, cam, picture, layout);
  return image;
}

Image Renderer::draw_certify_map(const Robot& robot, const CertifyMap& map) {
  Impl& r = *impl_;
  const detail::CertifyMapLayout layout = detail::certify_map_layout(robot, map, r.width, r.height);
  r.mesh.clear();
  r.mesh2.clear();
  detail::build_plot_mesh(layout.plot, layout.frame, r.mesh, r.mesh2);  // the grid and the box
  r.mesh2.clear();
  detail::build_certify_mesh(robot, map, layout.frame, r.mesh2);
  Image image = r.render_flat();
  detail::annotate_plot(image, r.text, layout.plot, layout.frame);
  detail::annotate_certify_map(image, r.text, robot, map, layout.frame);
  return image;
}

Image Renderer::draw_path(const Robot& robot, const Pose& q, const IkResult& ik, const PointPath& path) {
  Impl& r = *impl_;
  const detail::PathLayout layout = detail::make_path_layout(robot, path, r.width, r.height);
  const Camera& cam = layout.camera;
  SceneOptions scene;
  scene.title = path.title;
  scene.caption = false;
  scene.legend = false;
  r.mesh.clear();
  detail::build_robot_mesh(robot, q, ik, scene, r.mesh);
  r.begin(palette().background);
  const Eigen::Matrix4d mvp = cam.projection_matrix * cam.view_matrix;
  const detail::Lighting light = detail::lighting_for(cam);
  const int viewport[4] = {cam.viewport_x, cam.viewport_y, cam.viewport_width, cam.viewport_height};
  r.draw(r.mesh, mvp, light, false, cam.eye_W, cam.view_direction_W, cam.viewport_x, cam.viewport_y, cam.viewport_width,
         cam.viewport_height, true, viewport);
  // The path over the robot: hidden by nothing but itself.
  r.gl.Clear(GL_DEPTH_BUFFER_BIT);
  r.mesh.clear();
  detail::build_path_tube(path, layout, r.mesh);
  r.draw(r.mesh, mvp, light, false, cam.eye_W, cam.view_direction_W, cam.viewport_x, cam.viewport_y, cam.viewport_width,
         cam.viewport_height, true, viewport);
  // The projections, in pixels (x right, y down) as draw_plot's.
  r.mesh.clear();
  detail::build_path_panels(path, layout, r.mesh);
  const Eigen::Matrix4d pixels = pixels_to_clip(r.width, r.height);
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  r.draw(r.mesh, pixels, detail::Lighting{}, true, zero, zero, 0, 0, r.width, r.height, false);
  Image image = r.finish();
  detail::annotate_robot(image, r.text, cam, robot, q, ik, scene);
  detail::annotate_path(image, r.text, layout);
  return image;
}

Image Renderer::draw_robot_with_ball(const Robot& robot, const Pose& q, const IkResult& ik, const BallScene& ball,
                                     View view, const SceneOptions& options) {
  return impl_->robot_picture(robot, q, ik, view, options, &ball);
}

Image Renderer::draw_ball_figure(const BallFigure& figure) {
  Impl& r = *impl_;
  const detail::BallFigureLayout layout = detail::layout_ball_figure(figure, r.width, r.height);
  r.mesh.clear();
  r.mesh2.clear();
  detail::build_ball_figure_mesh(figure, layout, r.mesh, r.mesh2);
  Image image = r.render_flat();
  detail::annotate_ball_figure(image, r.text, figure, layout);
  return image;
}

}  // namespace hexaglide::render
