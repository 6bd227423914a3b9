// graspscope: viewer/render/gl_backend.cpp
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <map>
#include <memory>

#include "engine/core/error.h"
#include "viewer/render/backend.h"
#include "viewer/render/shader_program.h"

namespace graspscope::render {
namespace {

class GlBackend final : public Backend {
 public:
  GlBackend() {
    points_ = std::make_unique<ShaderProgram>("points.vert.glsl", "points.frag.glsl");
    grippers_ = std::make_unique<ShaderProgram>("grippers.vert.glsl", "shaded.frag.glsl");
    mesh_ = std::make_unique<ShaderProgram>("mesh.vert.glsl", "shaded.frag.glsl");
    glGenVertexArrays(1, &vao_);
    glGenVertexArrays(1, &gripperVao_);
  }

  ~GlBackend() override {
    for (auto& [id, tex] : colormapTextures_)
      glDeleteTextures(1, &tex);
    for (auto b : buffers_)
      glDeleteBuffers(1, &b);
    if (vao_) glDeleteVertexArrays(1, &vao_);
    if (gripperVao_) glDeleteVertexArrays(1, &gripperVao_);
    releaseTarget();
    releaseCache();
  }

  BufferHandle createBuffer(const void* data, std::size_t bytes) override {
    GLuint buffer = 0;
    glGenBuffers(1, &buffer);
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(bytes), data, GL_STATIC_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    buffers_.push_back(buffer);
    ++counters_.buffersCreated;
    counters_.bytesUploaded += bytes;
    return buffer;
  }

  void destroyBuffer(BufferHandle buffer) override {
    if (!buffer) return;
    const GLuint b = buffer;
    glDeleteBuffers(1, &b);
    std::erase(buffers_, buffer);
  }

  void beginFrame(int width, int height, const Eigen::Vector3f& bg) override {
    if (window_) {
      width_ = width;
      height_ = height;
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
    } else {
      ensureTarget(width, height);
      glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    }
    glViewport(0, 0, width, height);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    glDisable(GL_MULTISAMPLE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glClearColor(bg.x(), bg.y(), bg.z(), 1.f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    ++counters_.frames;
  }

  void drawPoints(const PointDraw& d, const Eigen::Matrix4f& viewProjection) override {
    if (d.count == 0 || !d.positions) return;
    glUseProgram(points_->id());
    glBindVertexArray(vao_);
    // Mesa caps attribute strides at 2048 bytes: 12-byte positions allow up to 170.
    const std::size_t every = std::clamp<std::size_t>(d.stride, 1, 128);
    const std::size_t count = (d.count + every - 1) / every;
    bindAttribute(0, d.positions, 3, GL_FLOAT, GL_FALSE, every);
    if (d.colors) {
      bindAttribute(1, d.colors, 3, GL_UNSIGNED_BYTE, GL_TRUE, every);
    } else {
      glDisableVertexAttribArray(1);
      glVertexAttrib3f(1, 0.8f, 0.8f, 0.8f);
    }
    if (d.scalars) {
      bindAttribute(2, d.scalars, 1, GL_FLOAT, GL_FALSE, every);
    } else {
      glDisableVertexAttribArray(2);
      glVertexAttrib1f(2, 0.f);
    }
    if (d.visibility) {
      bindAttribute(3, d.visibility, 1, GL_FLOAT, GL_FALSE, every);
    } else {
      glDisableVertexAttribArray(3);
      glVertexAttrib1f(3, 1.f);
    }
    glEnable(GL_PROGRAM_POINT_SIZE);
    glUniformMatrix4fv(points_->uniform("u_view_proj"), 1, GL_FALSE, viewProjection.data());
    glUniform1f(points_->uniform("u_point_size"), d.pointSize);
    glUniform1i(points_->uniform("u_color_mode"), static_cast<int>(d.mode));
    glUniform2f(points_->uniform("u_range"), d.range.min, d.range.max);
    glUniform3f(points_->uniform("u_uniform_color"), d.uniformColor.x(), d.uniformColor.y(),
                d.uniformColor.z());
    glUniform3f(points_->uniform("u_nan_color"), 0.5f, 0.5f, 0.5f);
    glUniform1i(points_->uniform("u_round"), d.round ? 1 : 0);
    glUniform1f(points_->uniform("u_muted"), d.muted);
    glUniform1i(points_->uniform("u_zero_context"), d.zeroAsContext && d.colors ? 1 : 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, colormapTexture(d.colormap));
    glUniform1i(points_->uniform("u_colormap"), 0);
    glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(count));
    glBindVertexArray(0);
    ++counters_.pointDraws;
  }

  void drawGrippers(const GripperDraw& d, const Eigen::Matrix4f& viewProjection) override {
    if (d.instanceCount == 0 || !d.instances || !d.templateVertices) return;
    glUseProgram(grippers_->id());
    glBindVertexArray(gripperVao_);
    const GLsizei tStride = kGripperTemplateFloats * sizeof(float),
                  iStride = kGripperInstanceFloats * sizeof(float);
    glBindBuffer(GL_ARRAY_BUFFER, d.templateVertices);
    for (GLuint a = 0; a < 3; ++a) {
      glEnableVertexAttribArray(a);
      glVertexAttribPointer(a, 3, GL_FLOAT, GL_FALSE, tStride,
                            reinterpret_cast<const void*>(std::uintptr_t(a * 12)));
      glVertexAttribDivisor(a, 0);
    }
    glBindBuffer(GL_ARRAY_BUFFER, d.instances);
    for (GLuint a = 3; a < 8; ++a) {
      glEnableVertexAttribArray(a);
      const GLint size = a == 7 ? 4 : 3;
      glVertexAttribPointer(a, size, GL_FLOAT, GL_FALSE, iStride,
                            reinterpret_cast<const void*>(std::uintptr_t((a - 3) * 12)));
      glVertexAttribDivisor(a, 1);
    }
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glUniformMatrix4fv(grippers_->uniform("u_view_proj"), 1, GL_FALSE, viewProjection.data());
    glUniform2f(grippers_->uniform("u_range"), d.range.min, d.range.max);
    glUniform1i(grippers_->uniform("u_categorical"), d.categorical ? 1 : 0);

    glUniform3f(grippers_->uniform("u_flag_color"), d.flaggedColor.x(), d.flaggedColor.y(),
                d.flaggedColor.z());
    glUniform3f(grippers_->uniform("u_eye"), d.eye.x(), d.eye.y(), d.eye.z());
    glUniform1f(grippers_->uniform("u_dim"), d.dim);
    glUniform3f(grippers_->uniform("u_dim_color"), d.dimColor.x(), d.dimColor.y(), d.dimColor.z());
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, colormapTexture(d.colormap));
    glUniform1i(grippers_->uniform("u_colormap"), 0);
    // The boxes are closed and wound outwards (create_mesh_box's order), and grasp rotations
    // are proper (validateGraspRows refuses det != 1): the back faces never show, and on a
    // software rasteriser skipping them saves a good part of the grippers' cost.
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    if (d.overSameDepth) glDepthFunc(GL_LEQUAL);
    glDrawArraysInstanced(GL_TRIANGLES, 0, static_cast<GLsizei>(d.templateVertexCount),
                          static_cast<GLsizei>(d.instanceCount));
    glDisable(GL_CULL_FACE);
    glDepthFunc(GL_LESS);
    glBindVertexArray(0);
    ++counters_.gripperDraws;
    counters_.lastGripperDim = d.dim;
  }

  void drawMesh(const MeshDraw& d, const Eigen::Matrix4f& viewProjection) override {
    if (!d.vertices || d.vertexCount == 0) return;
    glUseProgram(mesh_->id());
    glBindVertexArray(vao_);
    bindAttribute(0, d.vertices, 3, GL_FLOAT, GL_FALSE);
    for (GLuint a = 1; a < 3; ++a)
      glDisableVertexAttribArray(a);
    glUniformMatrix4fv(mesh_->uniform("u_view_proj"), 1, GL_FALSE, viewProjection.data());
    glUniform3f(mesh_->uniform("u_color"), d.color.x(), d.color.y(), d.color.z());
    glUniform3f(mesh_->uniform("u_eye"), d.eye.x(), d.eye.y(), d.eye.z());
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(d.vertexCount));
    glBindVertexArray(0);
    ++counters_.meshDraws;
  }

  void finish() override { glFinish(); }

  void setWindowTarget(bool window) override { window_ = window; }

  void cacheTarget() override {
    if (cacheWidth_ != width_ || cacheHeight_ != height_) {
      releaseCache();
      glGenFramebuffers(1, &cacheFbo_);
      glGenRenderbuffers(1, &cacheColor_);
      glBindRenderbuffer(GL_RENDERBUFFER, cacheColor_);
      glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width_, height_);
      glBindFramebuffer(GL_FRAMEBUFFER, cacheFbo_);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, cacheColor_);
      cacheWidth_ = width_;
      cacheHeight_ = height_;
    }
    blit(window_ ? 0 : fbo_, cacheFbo_, width_, height_);
    // The target again: the panels are drawn after this, and into whatever is bound.
    glBindFramebuffer(GL_FRAMEBUFFER, window_ ? 0 : fbo_);
  }

  bool restoreCachedTarget(int width, int height) override {
    if (!cacheFbo_ || width != cacheWidth_ || height != cacheHeight_) return false;
    if (!window_) ensureTarget(width, height);
    width_ = width;
    height_ = height;
    blit(cacheFbo_, window_ ? 0 : fbo_, width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, window_ ? 0 : fbo_);
    glViewport(0, 0, width, height);
    ++counters_.cachedTargetRestores;
    return true;
  }

  ImageRgba8 readPixels() override {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, window_ ? 0 : fbo_);
    if (window_) glReadBuffer(GL_BACK);
    return readBound(width_, height_);
  }

  // The bound read framebuffer's pixels, flipped to rows top to bottom.
  static ImageRgba8 readBound(int width, int height) {
    ImageRgba8 image(width, height);
    std::vector<std::uint8_t> raw(image.pixels.size());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, raw.data());
    const std::size_t row = static_cast<std::size_t>(width) * 4;
    for (int y = 0; y < height; ++y)  // OpenGL's rows run bottom to top
      std::memcpy(&image.pixels[y * row], &raw[(height - 1 - y) * row], row);
    return image;
  }

  std::string name() const override { return "opengl"; }
  BackendCounters counters() const override { return counters_; }

 private:
  // `every` > 1 reads every every-th element only (a level-of-detail subset without uploads).
  void bindAttribute(GLuint index, BufferHandle buffer, GLint size, GLenum type, GLboolean norm,
                     std::size_t every = 1) {
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glEnableVertexAttribArray(index);
    const std::size_t element = static_cast<std::size_t>(size) *
                                (type == GL_UNSIGNED_BYTE ? sizeof(GLubyte) : sizeof(GLfloat));
    const GLsizei stride = every > 1 ? static_cast<GLsizei>(every * element) : 0;
    glVertexAttribPointer(index, size, type, norm, stride, nullptr);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
  }

  GLuint colormapTexture(ColormapId id) {
    auto it = colormapTextures_.find(id);
    if (it != colormapTextures_.end()) return it->second;
    const auto& table = colormap(id).table();
    std::vector<float> texels(Colormap::kSize * 4);
    for (int i = 0; i < Colormap::kSize; ++i) {
      for (int c = 0; c < 3; ++c)
        texels[4 * i + c] = table[i][c];
      texels[4 * i + 3] = 1.f;
    }
    GLuint tex = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, Colormap::kSize, 1, 0, GL_RGBA, GL_FLOAT,
                 texels.data());
    const GLint filter = colormap(id).categorical() ? GL_NEAREST : GL_LINEAR;
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    colormapTextures_[id] = tex;
    return tex;
  }

  void ensureTarget(int width, int height) {
    if (fbo_ && width == width_ && height == height_) return;
    releaseTarget();
    width_ = width;
    height_ = height;
    glGenFramebuffers(1, &fbo_);
    glGenRenderbuffers(1, &color_);
    glGenRenderbuffers(1, &depth_);
    glBindRenderbuffer(GL_RENDERBUFFER, color_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw Error("cannot create a " + std::to_string(width) + "x" + std::to_string(height) +
                  " framebuffer (too large for this GL driver?)");
  }

  // Copies colour from one framebuffer to another of the same size (0 = the window's back
  // buffer), pixel for pixel.
  static void blit(GLuint from, GLuint to, int width, int height) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, from);
    if (from == 0) glReadBuffer(GL_BACK);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, to);
    if (to == 0) glDrawBuffer(GL_BACK);
    glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, to);
  }

  void releaseCache() {
    if (cacheFbo_) glDeleteFramebuffers(1, &cacheFbo_);
    if (cacheColor_) glDeleteRenderbuffers(1, &cacheColor_);
    cacheFbo_ = cacheColor_ = 0;
    cacheWidth_ = cacheHeight_ = 0;
  }

  void releaseTarget() {
    if (fbo_) glDeleteFramebuffers(1, &fbo_);
    if (color_) glDeleteRenderbuffers(1, &color_);
    if (depth_) glDeleteRenderbuffers(1, &depth_);
    fbo_ = color_ = depth_ = 0;
  }

  std::unique_ptr<ShaderProgram> points_, grippers_, mesh_;
  GLuint gripperVao_ = 0;
  GLuint vao_ = 0, fbo_ = 0, color_ = 0, depth_ = 0;
  GLuint cacheFbo_ = 0, cacheColor_ = 0;  ///< the last scene, for frames that change nothing
  int cacheWidth_ = 0, cacheHeight_ = 0;
  bool window_ = false;
  int width_ = 0, height_ = 0;
  std::vector<BufferHandle> buffers_;
  std::map<ColormapId, GLuint> colormapTextures_;
  BackendCounters counters_;
};

}  // namespace

std::unique_ptr<Backend> createGlBackend() {
  return std::make_unique<GlBackend>();
}

}  // namespace graspscope::render
