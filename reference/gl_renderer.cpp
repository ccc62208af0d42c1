// The Mesa reference renderer: the same Scene drawn by OpenGL 3.3 core on llvmpipe or softpipe,
// offscreen through EGL surfaceless or OSMesa, into an RGBA32F + DEPTH_COMPONENT32F FBO.
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <string>
#include <vector>

#include <glm/gtc/type_ptr.hpp>

#include "core/lighting.h"
#include "core/renderer.h"
#include "reference/gl_context.h"
#include "reference/gl_functions.h"
#include "reference/gl_textures.h"
#include "reference/mesa_renderer.h"
#include "reference/shader_sources.h"

namespace pcphong {
namespace {

// Mesa reads these when a context is created: the driver must be chosen first, and the shader
// cache must not be written to ~/.cache by surprise (MESA.md). A user who wants the cache sets
// MESA_SHADER_CACHE_DIR and it is used.
void prepare_mesa_environment(const std::string& driver) {
  setenv("GALLIUM_DRIVER", driver.c_str(), 1);
  setenv("LIBGL_ALWAYS_SOFTWARE", "1", 1);  // on a GPU machine, stay on the software reference
  if (!std::getenv("MESA_SHADER_CACHE_DIR")) setenv("MESA_SHADER_CACHE_DISABLE", "true", 0);
}

std::string mesa_version(const std::string& gl_version) {
  const auto at = gl_version.find("Mesa ");
  return at == std::string::npos ? "unknown" : gl_version.substr(at + 5);
}

struct Program {
  GLuint id = 0;
};

class MesaRenderer final : public Renderer {
 public:
  std::string name() const override { return "mesa"; }

  void render_into(const Scene& scene, const View& view, const RenderOptions& options, Image& frame) override {
    if (options.driver != "llvmpipe" && options.driver != "softpipe")
      throw RenderError("unknown driver '" + options.driver + "' (llvmpipe or softpipe)");
    if (options.backend != "egl" && options.backend != "osmesa")
      throw RenderError("unknown backend '" + options.backend + "' (egl or osmesa)");
    ensure_context(options);
    draw(scene, view, options, frame);
  }

  ~MesaRenderer() override { release(); }

 private:
  void release() {
    if (context_) {
      for (GLuint p : programs_) if (p) gl_.DeleteProgram(p);
    }
    for (GLuint& p : programs_) p = 0;
    context_.reset();
  }

  void ensure_context(const RenderOptions& o) {
    if (context_ && backend_ == o.backend && driver_ == o.driver) return;
    release();
    prepare_mesa_environment(o.driver);
    context_ = o.backend == "egl" ? make_egl_context() : make_osmesa_context();
    gl_ = load_gl_functions(*context_);
    backend_ = o.backend;
    driver_ = o.driver;
    renderer_string_ = reinterpret_cast<const char*>(gl_.GetString(GL_RENDERER));
    version_string_ = reinterpret_cast<const char*>(gl_.GetString(GL_VERSION));
    if (renderer_string_.find(o.driver) == std::string::npos)
      throw RenderError("asked for " + o.driver + " but Mesa gave '" + renderer_string_ + "'");
  }

  GLuint compile(GLenum type, const std::string& source) {
    const GLuint s = gl_.CreateShader(type);
    const char* text = source.c_str();
    gl_.ShaderSource(s, 1, &text, nullptr);
    gl_.CompileShader(s);
    GLint ok = 0;
    gl_.GetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      char log[2048] = {};
      gl_.GetShaderInfoLog(s, sizeof log, nullptr, log);
      throw RenderError(std::string("shader compilation failed: ") + log);
    }
    return s;
  }

  // The INTERP placeholder becomes the GLSL qualifier at compile time (--interp) and LIGHTING the
  // lighting shared by both programs (shaders/phong_lighting.glsl); Interp::Gouraud is the program
  // that lights the vertices (shaders/gouraud.*). `primitives` defines PRIMITIVE_ID, the fragment
  // shader's second output; `inputs` MATERIAL_INPUTS, the base colour per pixel (core/lighting.h,
  // MaterialInputs). Gouraud with material inputs is phong.vert and phong.frag with LIT_VERTICES:
  // the light sums at the vertices, the coefficients per pixel.
  GLuint program_for(Interp interp, bool primitives, bool inputs) {
    GLuint& p = programs_[int(interp) + (primitives ? 3 : 0) + (inputs ? 6 : 0)];
    if (p) return p;
    const std::string qualifier = interp == Interp::NoPerspective ? "noperspective" : "smooth";
    auto substitute = [&](std::string s) {
      auto replace = [&](const std::string& from, const std::string& to) {
        for (auto at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
      };
      // The line, not the word in comments. Built by appends: GCC 12 warns falsely (-Wrestrict) on
      // "\n" + std::string(...).
      std::string lighting = "\n";
      lighting.append(kPhongLighting).append("\n");
      replace("\nLIGHTING\n", lighting);
      replace("INTERP", qualifier);
      if (primitives) s.insert(s.find('\n', s.find("#version")) + 1, "#define PRIMITIVE_ID\n");
      if (inputs) s.insert(s.find('\n', s.find("#version")) + 1, "#define MATERIAL_INPUTS\n");
      if (inputs && interp == Interp::Gouraud) s.insert(s.find('\n', s.find("#version")) + 1, "#define LIT_VERTICES\n");
      return s;
    };
    const bool gouraud = interp == Interp::Gouraud && !inputs;
    const GLuint vs = compile(GL_VERTEX_SHADER, substitute(gouraud ? kGouraudVertexShader : kPhongVertexShader));
    const GLuint fs = compile(GL_FRAGMENT_SHADER, substitute(gouraud ? kGouraudFragmentShader : kPhongFragmentShader));
    p = gl_.CreateProgram();
    gl_.AttachShader(p, vs);
    gl_.AttachShader(p, fs);
    gl_.LinkProgram(p);
    gl_.DeleteShader(vs);
    gl_.DeleteShader(fs);
    GLint ok = 0;
    gl_.GetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) throw RenderError("shader program failed to link");
    return p;
  }

  GLint loc(GLuint program, const std::string& name) { return gl_.GetUniformLocation(program, name.c_str()); }

  void set_lights(GLuint program, const std::vector<EyeLight>& lights) {
    gl_.Uniform1i(loc(program, "u_light_count"), int(lights.size()));
    for (std::size_t i = 0; i < lights.size(); ++i) {
      const EyeLight& l = lights[i];
      auto at = [&](const char* n) { return loc(program, std::string(n) + "[" + std::to_string(i) + "]"); };
      gl_.Uniform1i(at("u_light_type"), l.type);
      gl_.Uniform3fv(at("u_light_position"), 1, glm::value_ptr(l.position));
      gl_.Uniform3fv(at("u_light_to_light"), 1, glm::value_ptr(l.to_light));
      gl_.Uniform3fv(at("u_light_spot_dir"), 1, glm::value_ptr(l.spot_direction));
      gl_.Uniform3fv(at("u_light_color"), 1, glm::value_ptr(l.color));
      gl_.Uniform1f(at("u_light_range"), l.range);
      gl_.Uniform1f(at("u_light_cos_outer"), l.cos_outer);
      gl_.Uniform1f(at("u_light_cos_inner"), l.cos_inner);
    }
  }

  struct DrawInputs {
    bool used = false;
    MaterialInputs in;
  };

  struct MeshBuffers {
    GLuint vao = 0, vbo[7] = {};  // positions, normals, indices, texcoords 0, colours, texcoords 1, tangents
    GLsizei count = 0;
  };

  std::vector<MeshBuffers> upload(const Scene& scene, const std::vector<DrawInputs>& inputs) {
    std::vector<MeshBuffers> out(scene.meshes.size());
    for (std::size_t i = 0; i < scene.meshes.size(); ++i) {
      const Mesh& m = scene.meshes[i];
      MeshBuffers& b = out[i];
      gl_.GenVertexArrays(1, &b.vao);
      gl_.BindVertexArray(b.vao);
      gl_.GenBuffers(7, b.vbo);
      gl_.BindBuffer(GL_ARRAY_BUFFER, b.vbo[0]);
      gl_.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(m.positions.size() * 12), m.positions.data(), GL_STATIC_DRAW);
      gl_.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
      gl_.EnableVertexAttribArray(0);
      gl_.BindBuffer(GL_ARRAY_BUFFER, b.vbo[1]);
      gl_.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(m.normals.size() * 12), m.normals.data(), GL_STATIC_DRAW);
      gl_.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
      gl_.EnableVertexAttribArray(1);
      if (inputs[i].used) upload_inputs(m, b);
      gl_.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, b.vbo[2]);
      gl_.BufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(m.indices.size() * 4), m.indices.data(), GL_STATIC_DRAW);
      b.count = GLsizei(m.indices.size());
    }
    gl_.BindVertexArray(0);
    return out;
  }

  // Vertex attribute `location` from `buffer`, `components` floats a vertex: the array where it
  // has one per vertex, else disabled (the shader reads the current attribute value).
  template <class V>
  void upload_attribute(GLuint location, GLuint buffer, const std::vector<V>& values, std::size_t vertices, GLint components) {
    if (values.size() != vertices) {
      gl_.DisableVertexAttribArray(location);
      return;
    }
    gl_.BindBuffer(GL_ARRAY_BUFFER, buffer);
    gl_.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(values.size() * sizeof(V)), values.data(), GL_STATIC_DRAW);
    gl_.VertexAttribPointer(location, components, GL_FLOAT, GL_FALSE, 0, nullptr);
    gl_.EnableVertexAttribArray(location);
  }

  // Attributes 2 to 5 of a mesh drawn with material inputs: its two sets of texture coordinates
  // (zeros where the mesh has none: a texture read at (0, 0)), its colours (the constant white of
  // the current attribute value where it has none) and the tangents a normal texture reads.
  void upload_inputs(const Mesh& m, MeshBuffers& b) {
    const GLuint uv_location[2] = {2, 4}, uv_buffer[2] = {b.vbo[3], b.vbo[5]};
    for (int set = 0; set < 2; ++set) {
      std::vector<glm::vec2> uv = m.texcoords[set];
      uv.resize(m.positions.size(), glm::vec2(0.0f));
      upload_attribute(uv_location[set], uv_buffer[set], uv, m.positions.size(), 2);
    }
    upload_attribute(3, b.vbo[4], m.colors, m.positions.size(), 4);
    upload_attribute(5, b.vbo[6], m.tangents, m.positions.size(), 4);
  }

  struct Target {
    GLuint fbo = 0, color = 0, depth = 0, primitive = 0;
  };

  GLuint make_texture(GLenum internal_format, GLenum format, GLenum type, int w, int h) {
    GLuint t = 0;
    gl_.GenTextures(1, &t);
    gl_.BindTexture(GL_TEXTURE_2D, t);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl_.TexImage2D(GL_TEXTURE_2D, 0, GLint(internal_format), w, h, 0, format, type, nullptr);
    return t;
  }

  // RGBA32F (or RGBA8) colour and DEPTH_COMPONENT32F depth; with `primitives`, an RG32UI second
  // target for (gl_PrimitiveID, instance).
  Target make_target(int w, int h, bool primitives, bool rgba8) {
    Target t;
    t.color = make_texture(rgba8 ? GL_RGBA8 : GL_RGBA32F, GL_RGBA, rgba8 ? GL_UNSIGNED_BYTE : GL_FLOAT, w, h);
    if (primitives) t.primitive = make_texture(GL_RG32UI, GL_RG_INTEGER, GL_UNSIGNED_INT, w, h);
    gl_.GenRenderbuffers(1, &t.depth);
    gl_.BindRenderbuffer(GL_RENDERBUFFER, t.depth);
    gl_.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, w, h);
    gl_.GenFramebuffers(1, &t.fbo);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, t.fbo);
    gl_.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t.color, 0);
    if (primitives) gl_.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, t.primitive, 0);
    gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, t.depth);
    const GLenum buffers[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
    gl_.DrawBuffers(primitives ? 2 : 1, buffers);
    gl_.ReadBuffer(GL_COLOR_ATTACHMENT0);
    if (gl_.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw RenderError("the RGBA32F + DEPTH_COMPONENT32F framebuffer is incomplete");
    return t;
  }

  // Each mesh's material inputs, found once a frame: whether it is drawn with them and their values.
  static std::vector<DrawInputs> draw_inputs(const Scene& scene, const RenderOptions&) {
    std::vector<DrawInputs> out(scene.meshes.size());
    for (std::size_t i = 0; i < scene.meshes.size(); ++i)
      if ((out[i].used = uses_material_inputs(scene, scene.meshes[i]))) out[i].in = mesh_material_inputs(scene, scene.meshes[i]);
    return out;
  }

  // Each instance with its mesh's program (with or without material inputs); a program's lights
  // and projection are set the first time it is used.
  void draw_instances(const Scene& scene, const View& view, const RenderOptions& options,
                      const std::vector<MeshBuffers>& buffers, const std::vector<DrawInputs>& inputs,
                      const TextureSet& textures) {
    const bool ortho = view.resolved.projection == Camera::Projection::Orthographic;
    const bool primitives = options.record_primitives && options.driver == "llvmpipe";
    const std::vector<EyeLight> lights = eye_lights(scene, view.view);
    std::vector<GLuint> prepared;
    for (std::size_t i = 0; i < scene.instances.size(); ++i) {
      const Instance& inst = scene.instances[i];
      const Mesh& mesh = scene.meshes[std::size_t(inst.mesh)];
      const DrawInputs& mesh_inputs = inputs[std::size_t(inst.mesh)];
      const GLuint program = program_for(options.interp, primitives, mesh_inputs.used);
      gl_.UseProgram(program);
      if (std::find(prepared.begin(), prepared.end(), program) == prepared.end()) {
        gl_.Uniform1i(loc(program, "u_orthographic"), ortho ? 1 : 0);
        set_lights(program, lights);
        prepared.push_back(program);
      }
      const DrawMatrices d = draw_matrices(view, inst);
      gl_.Uniform1ui(loc(program, "u_instance"), GLuint(i));
      const PhongMaterial m = phong_material(scene, mesh.material);
      gl_.UniformMatrix4fv(loc(program, "u_model_view"), 1, GL_FALSE, glm::value_ptr(d.model_view));
      gl_.UniformMatrix4fv(loc(program, "u_mvp"), 1, GL_FALSE, glm::value_ptr(d.mvp));
      gl_.UniformMatrix3fv(loc(program, "u_normal_matrix"), 1, GL_FALSE, glm::value_ptr(d.normal_matrix));
      gl_.Uniform3fv(loc(program, "u_ambient"), 1, glm::value_ptr(m.ambient));
      gl_.Uniform3fv(loc(program, "u_diffuse"), 1, glm::value_ptr(m.diffuse));
      gl_.Uniform3fv(loc(program, "u_specular"), 1, glm::value_ptr(m.specular));
      gl_.Uniform1f(loc(program, "u_shininess"), m.shininess);
      gl_.Uniform1i(loc(program, "u_double_sided"), m.double_sided ? 1 : 0);
      if (mesh_inputs.used) {
        set_material_inputs(gl_, program, mesh_inputs.in, textures);
        if (mesh.colors.size() != mesh.positions.size()) gl_.VertexAttrib4f(3, 1.0f, 1.0f, 1.0f, 1.0f);
      }
      // alphaMode BLEND: over what is drawn, in draw order (glTF 2.0 spec. 3.9.4), depth written as
      // for any fragment. Integer targets (the primitive ids) are never blended (GL 4.6 17.3.6).
      if (mesh_inputs.used && mesh_inputs.in.blend) {
        gl_.Enable(GL_BLEND);
        gl_.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
      } else {
        gl_.Disable(GL_BLEND);
      }
      if (m.double_sided) gl_.Disable(GL_CULL_FACE);
      else gl_.Enable(GL_CULL_FACE);
      gl_.FrontFace(d.mirrored ? GL_CW : GL_CCW);
      gl_.BindVertexArray(buffers[inst.mesh].vao);
      // Points of size 1 and lines of width 1, GL's defaults (the vertex shader writes no
      // gl_PointSize): llvmpipe's rules for them are docs/points-and-lines.md's.
      const GLenum mode = mesh.topology == Topology::Points ? GL_POINTS : mesh.topology == Topology::Lines ? GL_LINES : GL_TRIANGLES;
      gl_.DrawElements(mode, buffers[inst.mesh].count, GL_UNSIGNED_INT, nullptr);
    }
  }

  void draw(const Scene& scene, const View& view, const RenderOptions& options, Image& image) {
    const int w = view.size.width, h = view.size.height;
    // softpipe draws nothing from a shader that reads gl_PrimitiveID (seen with Mesa 22.3.6): its
    // pixels carry no triangle ids.
    const bool primitives = options.record_primitives && options.driver == "llvmpipe";
    const Target target = make_target(w, h, primitives, options.colour8);
    const std::vector<DrawInputs> inputs = draw_inputs(scene, options);
    const std::vector<MeshBuffers> buffers = upload(scene, inputs);
    gl_.Viewport(view.viewport.x, view.viewport.y, view.viewport.width, view.viewport.height);
    gl_.ClearColor(0, 0, 0, 0);  // alpha 0 marks pixels no fragment reached (the shader writes 1)
    gl_.ClearDepth(1.0);
    gl_.Enable(GL_DEPTH_TEST);
    gl_.DepthFunc(GL_LESS);
    gl_.CullFace(GL_BACK);
    std::vector<MaterialInputs> textured;
    for (const DrawInputs& d : inputs)
      if (d.used) textured.push_back(d.in);
    const TextureSet textures = upload_textures(gl_, scene, textured);

    const auto start = std::chrono::steady_clock::now();
    gl_.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    const GLuint no_primitive[4] = {PrimitiveId::kNone, PrimitiveId::kNone, 0, 0};
    if (primitives) gl_.ClearBufferuiv(GL_COLOR, 1, no_primitive);
    draw_instances(scene, view, options, buffers, inputs, textures);
    gl_.Finish();
    const double frame_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

    // Sized, not cleared: the reads below write every pixel's colour and depth, and coverage is the
    // colour's alpha (cleared to 0 above; the shader writes 1).
    image.resize(w, h, options.colour8 ? ColourFormat::Unorm8 : ColourFormat::Float);
    gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
    static_assert(sizeof(Rgba8) == 4);
    if (options.colour8) gl_.ReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba8.data());
    else gl_.ReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, image.rgba.data());
    gl_.ReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_FLOAT, image.depth.data());
    fill_coverage_from_alpha(image);
    if (primitives) {
      image.primitive.resize(image.pixel_count());
      static_assert(sizeof(PrimitiveId) == 8);
      gl_.ReadBuffer(GL_COLOR_ATTACHMENT1);
      gl_.ReadPixels(0, 0, w, h, GL_RG_INTEGER, GL_UNSIGNED_INT, image.primitive.data());
      gl_.ReadBuffer(GL_COLOR_ATTACHMENT0);
    }
    const GLenum error = gl_.GetError();

    for (const MeshBuffers& b : buffers) {
      gl_.DeleteBuffers(7, b.vbo);
      gl_.DeleteVertexArrays(1, &b.vao);
    }
    gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
    gl_.DeleteFramebuffers(1, &target.fbo);
    gl_.DeleteTextures(1, &target.color);
    if (target.primitive) gl_.DeleteTextures(1, &target.primitive);
    gl_.DeleteRenderbuffers(1, &target.depth);
    delete_textures(gl_, textures);
    if (error != GL_NO_ERROR) throw RenderError("OpenGL error " + std::to_string(error) + " while drawing");

    image.metadata = {{"renderer", "mesa"}, {"backend", options.backend}, {"driver", options.driver},
                      {"interp", interp_name(options.interp)},
                      {"gl_renderer", renderer_string_}, {"gl_version", version_string_},
                      {"mesa_version", mesa_version(version_string_)}, {"frame_ms", std::to_string(frame_ms)}};
  }

  std::unique_ptr<GlContext> context_;
  GlFunctions gl_;
  std::string backend_, driver_, renderer_string_, version_string_;
  // smooth, noperspective, gouraud; then the same with PRIMITIVE_ID; then all six with
  // MATERIAL_INPUTS (gouraud's: LIT_VERTICES).
  GLuint programs_[12] = {};
};

}  // namespace

std::unique_ptr<Renderer> make_mesa_renderer() { return std::make_unique<MesaRenderer>(); }

}  // namespace pcphong
