// The one file that includes OSMesa and OpenGL (legacy fixed-function GL is all the views
// need, and compiles no shaders of ours).

#include "sceam/render/offscreen_renderer.hpp"

#include <GL/osmesa.h>
// osmesa.h includes GL/gl.h.

#include <cstdint>
#include <cstdlib>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "sceam/render/bitmap_font.hpp"

namespace sceam {
namespace {

// OSMesa's framebuffers live in one process-wide list shared by all contexts, so no two
// renders may run at once anywhere in the process: the lock guards that library state.
std::mutex& OsMesaLock() {
  static std::mutex lock;
  return lock;
}

void SetColour(const Rgb& colour) { glColor3ub(colour.r, colour.g, colour.b); }

void Draw(const TriangleBatch& batch) {
  if (batch.indices.empty()) return;
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(3, GL_FLOAT, sizeof(ScenePoint), batch.positions.data());
  glColorPointer(3, GL_UNSIGNED_BYTE, sizeof(Rgb), batch.colours.data());
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(batch.indices.size()), GL_UNSIGNED_INT,
                 batch.indices.data());
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
}

void Draw(const LineBatch& batch) {
  if (batch.points.size() < 2) return;
  SetColour(batch.colour);
  glLineWidth(batch.width_px);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(3, GL_FLOAT, sizeof(ScenePoint), batch.points.data());
  const GLenum mode = batch.mode == LineMode::kStrip  ? GL_LINE_STRIP
                      : batch.mode == LineMode::kLoop ? GL_LINE_LOOP
                                                      : GL_LINES;
  glDrawArrays(mode, 0, static_cast<GLsizei>(batch.points.size()));
  glDisableClientState(GL_VERTEX_ARRAY);
}

void Draw(const MarkerBatch& batch) {
  if (batch.points.empty()) return;
  SetColour(batch.colour);
  glPointSize(batch.size_px);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(3, GL_FLOAT, sizeof(ScenePoint), batch.points.data());
  glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(batch.points.size()));
  glDisableClientState(GL_VERTEX_ARRAY);
}

void Draw(const GreyQuad& quad) {
  if (quad.image.width <= 0 || quad.image.height <= 0) return;
  GLuint texture = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, quad.image.width, quad.image.height, 0, GL_LUMINANCE,
               GL_UNSIGNED_BYTE, quad.image.pixels.data());
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glEnable(GL_TEXTURE_2D);
  // Texture row 0 is the image's top row, which lies at max.y.
  glBegin(GL_QUADS);
  glTexCoord2f(0.0f, 1.0f);
  glVertex3f(quad.min.x(), quad.min.y(), quad.z);
  glTexCoord2f(1.0f, 1.0f);
  glVertex3f(quad.max.x(), quad.min.y(), quad.z);
  glTexCoord2f(1.0f, 0.0f);
  glVertex3f(quad.max.x(), quad.max.y(), quad.z);
  glTexCoord2f(0.0f, 0.0f);
  glVertex3f(quad.min.x(), quad.max.y(), quad.z);
  glEnd();
  glDisable(GL_TEXTURE_2D);
  glDeleteTextures(1, &texture);
}

}  // namespace

struct OffscreenRenderer::Context {
  OSMesaContext context = nullptr;
  std::vector<std::uint8_t> rgba;
};

OffscreenRenderer::OffscreenRenderer() : context_(std::make_unique<Context>()) {
  std::lock_guard lock(OsMesaLock());
  const int attributes[] = {
      OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, 0};
  context_->context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (context_->context == nullptr) {
    context_->context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  }
  if (context_->context == nullptr) throw std::runtime_error("OSMesa: cannot create a context");
}

OffscreenRenderer::~OffscreenRenderer() {
  std::lock_guard lock(OsMesaLock());
  OSMesaDestroyContext(context_->context);
}

RgbImage OffscreenRenderer::Render(const DrawList& list) {
  if (list.width_px < kMinRenderSide || list.width_px > kMaxRenderSide ||
      list.height_px < kMinRenderSide || list.height_px > kMaxRenderSide) {
    std::abort();  // the views validate sizes; anything else is a bug
  }
  const int width = list.width_px;
  const int height = list.height_px;
  RgbImage image(width, height);
  {
    std::lock_guard lock(OsMesaLock());
    std::vector<std::uint8_t>& rgba = context_->rgba;
    rgba.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
    if (!OSMesaMakeCurrent(context_->context, rgba.data(), GL_UNSIGNED_BYTE, width, height)) {
      throw std::runtime_error("OSMesa: cannot make the context current");
    }
    // Row 0 of the buffer is the image's top row, as PNG wants it.
    OSMesaPixelStore(OSMESA_Y_UP, 0);
    glViewport(0, 0, width, height);
    glDisable(GL_LIGHTING);
    glDisable(GL_CULL_FACE);
    glDisable(GL_DITHER);
    glShadeModel(GL_SMOOTH);
    glDepthFunc(GL_LEQUAL);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixf(list.clip_from_scene.data());
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(list.background.r / 255.0f, list.background.g / 255.0f, list.background.b / 255.0f,
                 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (const DrawItem& item : list.items) {
      if (item.depth_test) {
        glEnable(GL_DEPTH_TEST);
      } else {
        glDisable(GL_DEPTH_TEST);
      }
      std::visit([](const auto& primitive) { Draw(primitive); }, item.primitive);
    }
    glFinish();
    for (std::size_t pixel = 0, count = rgba.size() / 4; pixel < count; ++pixel) {
      image.pixels[pixel * 3] = rgba[pixel * 4];
      image.pixels[pixel * 3 + 1] = rgba[pixel * 4 + 1];
      image.pixels[pixel * 3 + 2] = rgba[pixel * 4 + 2];
    }
    // Unbinds, so that the buffer may be reallocated and another thread may render next.
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  }
  for (const TextLabel& label : list.labels) {
    DrawText(image, label.text, label.anchor, label.colour, label.scale);
  }
  return image;
}

}  // namespace sceam
