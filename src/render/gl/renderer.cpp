#include "hexaglide/render/renderer.hpp"

#include <algorithm>
#include <cstring>
#include <optional>
#include <string>

#include "gl/gl_api.hpp"
#include "gl/osmesa_context.hpp"
#include "gl/pixel_box.hpp"
#include "gl/scene_detail.hpp"
#include "pictures/accuracy_map_detail.hpp"
#include "pictures/ball_pictures_detail.hpp"
#include "pictures/certify_map_detail.hpp"
#include "pictures/path_picture_detail.hpp"
#include "pictures/plot_detail.hpp"
#include "pictures/plot_panels_detail.hpp"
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
  detail::Mesh mesh, mesh2, backdrop;
  std::vector<std::uint8_t> readback;
  /// One camera's part of a robot picture: the whole 3-D view, or the ball's close-up inset,
  /// cleared to its own background and drawn inside its viewport only.
  struct ScenePass {
    Camera camera;
    bool orthographic = false;
    bool inset = false;
    detail::PixelBox viewport() const {
      return {camera.viewport_x, camera.viewport_y, camera.viewport_x + camera.viewport_width,
              camera.viewport_y + camera.viewport_height};
    }
  };

  /// The last robot picture's backdrop as drawn by its passes (its samples, colour and depth,
  /// and its resolved picture), and what was drawn with which cameras. The frames of a video
  /// restore the samples by a copy instead of drawing the floor, its grid and the base prism
  /// again, and resolve and read back only the boxes the moving parts cover, the rest being the
  /// kept picture's: the same pixels for less than half the work (README, "Speed").
  struct KeptBackdrop {
    GLuint fbo = 0, colour = 0, depth = 0;
    std::vector<detail::Vertex> vertices;
    std::vector<ScenePass> passes;
    bool valid = false;
    Image picture;  ///< the backdrop resolved, as finish() reads it
    /// Whether the multisampled framebuffer holds the backdrop outside `stale`, the boxes the
    /// last frame drew over it; false once any other picture used the framebuffer.
    bool in_framebuffer = false;
    std::vector<detail::PixelBox> stale;
  } kept;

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
      gl.DeleteFramebuffers(1, &kept.fbo);
      GLuint rbs[5] = {msaa_colour, msaa_depth, resolve_colour, kept.colour, kept.depth};
      gl.DeleteRenderbuffers(5, rbs);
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

  /// Makes the multisampled framebuffer current, whole, for the program's drawing.
  void bind_for_drawing() {
    context.make_current();
    gl.BindFramebuffer(GL_FRAMEBUFFER, msaa_fbo);
    gl.Viewport(0, 0, width, height);
    gl.Disable(GL_SCISSOR_TEST);
    gl.UseProgram(program);
    gl.BindVertexArray(vao);
    gl.BindBuffer(GL_ARRAY_BUFFER, vbo);
  }

  void begin(Rgb background) {
    bind_for_drawing();
    kept.in_framebuffer = false;
    gl.ClearColor(background.r / 255.0f, background.g / 255.0f, background.b / 255.0f, 1.0f);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }

  /// Copies the colour and depth of every sample in `box` from framebuffer `from` to `to`
  /// (same size and sample count: an exact copy), and leaves the multisampled one bound.
  void copy_samples(GLuint from, GLuint to, const detail::PixelBox& box) {
    gl.Disable(GL_SCISSOR_TEST);
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, from);
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, to);
    const int y0 = height - box.y1, y1 = height - box.y0;
    gl.BlitFramebuffer(box.x0, y0, box.x1, y1, box.x0, y0, box.x1, y1, GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT,
                       GL_NEAREST);
    gl.BindFramebuffer(GL_FRAMEBUFFER, msaa_fbo);
  }

  detail::PixelBox whole() const { return {0, 0, width, height}; }

  /// The framebuffer the backdrop is kept in, made on first use.
  void make_backdrop_framebuffer() {
    if (kept.fbo != 0) return;
    GLuint rbs[2];
    gl.GenRenderbuffers(2, rbs);
    kept.colour = rbs[0];
    kept.depth = rbs[1];
    gl.BindRenderbuffer(GL_RENDERBUFFER, kept.colour);
    gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
    gl.BindRenderbuffer(GL_RENDERBUFFER, kept.depth);
    gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
    gl.GenFramebuffers(1, &kept.fbo);
    gl.BindFramebuffer(GL_FRAMEBUFFER, kept.fbo);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, kept.colour);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, kept.depth);
    if (gl.GetError() != GL_NO_ERROR || gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw RenderError("not enough memory for a second " + std::to_string(width) + " x " + std::to_string(height) +
                        " picture with " + std::to_string(samples) + " samples");
    gl.BindFramebuffer(GL_FRAMEBUFFER, msaa_fbo);
  }

  static bool same_pass(const ScenePass& a, const ScenePass& b) {
    const Camera &p = a.camera, &q = b.camera;
    return a.orthographic == b.orthographic && a.inset == b.inset && p.view_matrix == q.view_matrix &&
           p.projection_matrix == q.projection_matrix && p.eye_W == q.eye_W &&
           p.view_direction_W == q.view_direction_W && a.viewport() == b.viewport();
  }

  /// Whether the kept backdrop is `backdrop` drawn by `passes`, which then give the same samples.
  bool backdrop_is_kept(const std::vector<ScenePass>& passes) const {
    const std::vector<detail::Vertex>& v = backdrop.vertices();
    return kept.valid && kept.passes.size() == passes.size() &&
           std::equal(passes.begin(), passes.end(), kept.passes.begin(), same_pass) &&
           kept.vertices.size() == v.size() &&
           std::memcmp(kept.vertices.data(), v.data(), v.size() * sizeof(detail::Vertex)) == 0;
  }

  /// Draws `m` as seen by `pass`, inside `scissor` when given (else in the inset's viewport for
  /// an inset, unclipped for the main view).
  void draw_pass(const detail::Mesh& m, const ScenePass& pass, const detail::PixelBox* scissor = nullptr) {
    const Camera& c = pass.camera;
    const detail::PixelBox clip = scissor != nullptr ? *scissor : pass.viewport();
    const int box[4] = {clip.x0, clip.y0, clip.width(), clip.height()};
    draw(m, c.projection_matrix * c.view_matrix, detail::lighting_for(c), pass.orthographic, c.eye_W,
         c.view_direction_W, c.viewport_x, c.viewport_y, c.viewport_width, c.viewport_height, true,
         scissor != nullptr || pass.inset ? box : nullptr);
  }

  /// Starts a robot picture with `backdrop` drawn by `passes` over the background (an inset's
  /// viewport cleared first): copied from the kept one when it is the same (only where the last
  /// frame drew over it), else drawn and kept.
  void begin_with_backdrop(const std::vector<ScenePass>& passes) {
    if (backdrop_is_kept(passes)) {
      bind_for_drawing();
      if (!kept.in_framebuffer) kept.stale = {whole()};
      for (const detail::PixelBox& box : kept.stale)
        if (!box.empty()) copy_samples(kept.fbo, msaa_fbo, box);
      kept.in_framebuffer = true;
      kept.stale.clear();
      return;
    }
    begin(palette().background);
    for (const ScenePass& pass : passes) {
      if (pass.inset) clear_region(pass.viewport(), detail::kInsetBackground);
      draw_pass(backdrop, pass);
    }
    make_backdrop_framebuffer();
    copy_samples(msaa_fbo, kept.fbo, whole());
    kept.picture = finish({whole()});
    kept.vertices = backdrop.vertices();
    kept.passes = passes;
    kept.valid = true;
    kept.in_framebuffer = true;
    kept.stale.clear();
    bind_for_drawing();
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
  Image finish() { return finish({whole()}); }

  /// The picture with the samples of `boxes` resolved and read back, and the rest (which must
  /// be the kept backdrop's, untouched since it was kept) the kept picture's.
  Image finish(const std::vector<detail::PixelBox>& boxes) {
    const bool whole_picture = std::find(boxes.begin(), boxes.end(), whole()) != boxes.end();
    Image image;
    if (whole_picture || !kept.valid) {
      image.width = width;
      image.height = height;
      image.pixels.resize(static_cast<std::size_t>(width) * height * 3);
    } else {
      image = kept.picture;
    }
    gl.Disable(GL_SCISSOR_TEST);  // the resolve blit obeys the scissor
    for (const detail::PixelBox& box : boxes)
      if (!box.empty()) read_resolved(box, image);
    gl.BindFramebuffer(GL_FRAMEBUFFER, msaa_fbo);
    const GLenum error = gl.GetError();
    if (error != GL_NO_ERROR) throw RenderError("OpenGL error " + std::to_string(error) + " while drawing");
    return image;
  }

  /// Resolves the samples of `box` and reads them into the same pixels of `image`.
  void read_resolved(const detail::PixelBox& box, Image& image) {
    const int gl_y0 = height - box.y1, gl_y1 = height - box.y0;
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo);
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo);
    gl.BlitFramebuffer(box.x0, gl_y0, box.x1, gl_y1, box.x0, gl_y0, box.x1, gl_y1, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo);
    gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl.ReadPixels(box.x0, gl_y0, box.width(), box.height(), GL_RGBA, GL_UNSIGNED_BYTE, readback.data());
    const int w = box.width();
    for (int row = 0; row < box.height(); ++row) {
      // ReadPixels gives the bottom row first.
      const std::uint8_t* src = &readback[static_cast<std::size_t>(box.height() - 1 - row) * w * 4];
      std::uint8_t* dst = &image.pixels[(static_cast<std::size_t>(box.y0 + row) * width + box.x0) * 3];
      for (int x = 0; x < w; ++x) {
        dst[3 * x] = src[4 * x];
        dst[3 * x + 1] = src[4 * x + 1];
        dst[3 * x + 2] = src[4 * x + 2];
      }
    }
  }

  /// Clears colour and depth inside `box`.
  void clear_region(const detail::PixelBox& box, Rgb colour) {
    gl.Enable(GL_SCISSOR_TEST);
    gl.Scissor(box.x0, height - box.y1, box.width(), box.height());
    gl.ClearColor(colour.r / 255.0f, colour.g / 255.0f, colour.b / 255.0f, 1.0f);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.Disable(GL_SCISSOR_TEST);
  }

  /// The robot at pose q seen in `view`, with the ball of `ball` when it is given.
  Image robot_picture(const Robot& robot, const Pose& q, const IkResult& ik, View view, const SceneOptions& options,
                      const BallScene* ball) {
    std::vector<ScenePass> passes{{make_camera(robot, view, width, height), view == View::plan, false}};
    // With the ball, the same scene again, close up, in a corner: the ball is small in the
    // whole robot.
    if (ball != nullptr)
      if (const std::optional<Camera> inset = detail::ball_inset_camera(robot, q, width, height))
        passes.push_back({*inset, false, true});
    backdrop.clear();
    detail::build_robot_backdrop(robot, options, backdrop);
    mesh.clear();
    detail::build_robot_moving_parts(robot, q, ik, options, mesh);
    if (ball != nullptr) detail::add_ball_mesh(robot, q, *ball, mesh);

    // The backdrop first (kept from the last frame when the same), then the moving parts in each
    // pass. An inset's viewport shows only its own pass: the main view's moving parts are
    // drawn around it, which gives the samples that drawing them first and clearing the inset
    // over them gave.
    begin_with_backdrop(passes);
    // Until this frame is read back whole, the framebuffer's state is unknown to the next one
    // (an exception on the way leaves it drawn over where nobody recorded).
    kept.in_framebuffer = false;
    const Camera& cam = passes.front().camera;
    const detail::PixelBox moving =
        detail::covered_box(mesh, cam.projection_matrix * cam.view_matrix, cam.viewport_x, cam.viewport_y,
                            cam.viewport_width, cam.viewport_height, width, height);
    if (passes.size() == 1) {
      draw_pass(mesh, passes.front());
    } else {
      for (const detail::PixelBox& around : detail::boxes_around(passes.back().viewport(), whole())) {
        const detail::PixelBox part = around.intersected(moving);
        if (!part.empty()) draw_pass(mesh, passes.front(), &part);
      }
      draw_pass(mesh, passes.back());
    }
    std::vector<detail::PixelBox> drawn{moving};
    if (passes.size() > 1) drawn.push_back(passes.back().viewport());
    Image image = finish(drawn);
    kept.stale = std::move(drawn);
    kept.in_framebuffer = true;
    detail::annotate_robot(image, text, cam, robot, q, ik, options);
    if (passes.size() > 1) detail::frame_ball_inset(image, text, passes.back().camera);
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
    const detail::PastedAt at = detail::paste_scaled(out, view, column * layout.cell_width,
                                                     layout.header + row * layout.cell_height + layout.label_height,
                                                     layout.cell_width, layout.cell_height - layout.label_height);
    // Each leg numbered beside its slider, as in the single robot pictures (there at
    // 11.5 px radius), at the panel's scale but never too small to read.
    for (int i = 0; i < kLegs; ++i) {
      const Leg& leg = robot.leg(i);
      const Eigen::Vector3d out_W = Eigen::Vector3d(leg.rail_point_W.x(), leg.rail_point_W.y(), 0.0).normalized();
      const Eigen::Vector2d p = cam.project(leg.slider_point_W(panel.ik.z[i]) + out_W * 105.0);
      detail::leg_badge(out, r.text, at.x0 + at.f * (p.x() - cam.viewport_x), at.y0 + at.f * (p.y() - cam.viewport_y),
                        std::max(7.0, 11.5 * layout.scale * at.f), i, scene);
    }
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
  detail::build_section_panels(picture, layout, r.mesh2);
  r.begin(palette().background);
  r.draw(r.mesh, cam.projection_matrix * cam.view_matrix, detail::lighting_for(cam), false, cam.eye_W,
         cam.view_direction_W, cam.viewport_x, cam.viewport_y, cam.viewport_width, cam.viewport_height, true);
  // The solid in the same depth buffer, under its own softer lights.
  r.mesh.clear();
  detail::build_workspace_solid(picture, r.mesh);
  r.draw(r.mesh, cam.projection_matrix * cam.view_matrix, detail::solid_lighting(cam), false, cam.eye_W,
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

Image Renderer::draw_accuracy_map(const Robot& robot, const AccuracyPicture& picture) {
  Impl& r = *impl_;
  const detail::AccuracyLayout layout = detail::accuracy_layout(robot, picture, r.width, r.height);
  r.mesh.clear();
  r.mesh2.clear();
  detail::build_accuracy_mesh(robot, picture, layout, r.mesh);
  Image image = r.render_flat();
  detail::annotate_accuracy(image, r.text, robot, picture, layout);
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
  // The path over the robot: hidden by nothing but itself, its dark outline first.
  for (const bool outline : {true, false}) {
    r.gl.Clear(GL_DEPTH_BUFFER_BIT);
    r.mesh.clear();
    detail::build_path_tube(path, layout, r.mesh, outline);
    r.draw(r.mesh, mvp, light, false, cam.eye_W, cam.view_direction_W, cam.viewport_x, cam.viewport_y,
           cam.viewport_width, cam.viewport_height, true, viewport);
  }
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
  return draw_plot_with_panels({figure.plan, true, figure.panels});
}

Image Renderer::draw_plot_with_panels(const PlotWithPanels& figure) {
  Impl& r = *impl_;
  const detail::PlotPanelsLayout layout = detail::layout_plot_with_panels(figure, r.width, r.height);
  r.mesh.clear();
  r.mesh2.clear();
  detail::build_plot_with_panels_mesh(figure, layout, r.mesh, r.mesh2);
  Image image = r.render_flat();
  detail::annotate_plot_with_panels(image, r.text, figure, layout);
  return image;
}

}  // namespace hexaglide::render
