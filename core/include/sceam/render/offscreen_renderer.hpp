#pragma once

#include <memory>

#include "sceam/render/draw_list.hpp"
#include "sceam/render/rgb_image.hpp"

namespace sceam {

// Rasterises a DrawList without a display, in software (Mesa's OSMesa). The same list
// gives the same picture on every run.
//
// Thread safety: Render may be called from any number of threads at once. OSMesa keeps
// its framebuffers in a process-wide list that contexts of equal size share, so renders
// of all instances in the process are serialised; one instance per process is enough, and
// reusing it avoids compiling Mesa's shaders again for a new context.
class OffscreenRenderer {
 public:
  // Throws std::runtime_error when no OSMesa context can be created.
  OffscreenRenderer();
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // The list's size must be within kMinRenderSide..kMaxRenderSide (checked: a bug
  // otherwise, the views validate it).
  RgbImage Render(const DrawList& list);

 private:
  struct Context;
  std::unique_ptr<Context> context_;
};

}  // namespace sceam
