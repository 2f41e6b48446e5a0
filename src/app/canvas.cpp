// The 3D view's tiles through one canvas into the frame (canvas.hpp).
#include "app/canvas.hpp"

#include "render/gl.hpp"

#include "app/app.hpp"
#include "app/frame_cache.hpp"
#include "app/lecture/host.hpp"
#include "render/renderer.hpp"

namespace app {
namespace {

bool same_tiles(const std::vector<lecture::Tile>& a, const std::vector<AppState::DrawnTile>& b) {
  if (a.size() != b.size() || a.empty()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].x != b[i].x || a[i].y != b[i].y || !same_frame(a[i].frame, b[i].frame)) return false;
  return true;
}

}  // namespace

render::PixelRect canvas_rect(const AppState& st) {
  const int fbh = st.layout.fb_height;
  return {0, fbh - lecture::tiles_height(st), st.layout.view_width, fbh};
}

render::PixelRect band_rect(const AppState& st) {
  return {0, 0, st.layout.view_width, lecture::caption_band_pixels(st)};
}

void draw_canvas(AppState& st, render::Renderer& renderer) {
  const int width = st.layout.view_width, height = lecture::tiles_height(st);
  // The 3D view fills [0, view_width) down to lecture mode's caption band (cleared below), and the
  // opaque panel covers the rest, so the frame needs no full clear (on llvmpipe a
  // full-window clear costs ~1 ms). The tiles are drawn into one canvas of the view's size, and
  // drawn again only when one of them changed (frame_cache.hpp: a still airplane costs no CPU).
  std::vector<lecture::Tile> tiles = lecture::view_tiles(st);
  if (tiles.empty() || same_tiles(tiles, st.last_tiles)) return;
  // (an uncovered corner, with an odd tile count, shows the background)
  const render::FrameDesc& first = tiles.front().frame;
  std::vector<render::CanvasTile> canvas;
  for (const lecture::Tile& t : tiles) canvas.push_back({&t.frame, t.x, height - t.y - t.frame.height});
  renderer.draw_canvas(width, height, first.msaa_samples, first.background, canvas);
  st.last_tiles.clear();
  for (lecture::Tile& t : tiles) st.last_tiles.push_back({std::move(t.frame), t.x, t.y});
}

void present_canvas(const AppState& st, render::Renderer& renderer, unsigned framebuffer,
                    const std::vector<render::PixelRect>& only) {
  const render::PixelRect canvas = canvas_rect(st);
  std::vector<render::PixelRect> in_canvas;  // canvas pixels
  for (const render::PixelRect& r : only)
    if (const render::PixelRect c = render::intersect(r, canvas); !c.empty()) in_canvas.push_back(c.moved(0, -canvas.y0));
  // (again, if nothing changed: the samples stay)
  renderer.resolve_into(framebuffer, canvas.x0, canvas.y0, in_canvas);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glViewport(0, 0, st.layout.fb_width, st.layout.fb_height);
  // Lecture mode's caption band: this clear IS its background (caption.cpp draws only the text and
  // boxes over it), done now so that a "3D view only" screenshot, read before the UI is drawn, has
  // a clean strip too. Without it the strip would show stale pixels.
  const render::PixelRect band = band_rect(st);
  if (band.empty()) return;
  glEnable(GL_SCISSOR_TEST);
  set_clear_color_8bit(232, 235, 241);
  for (const render::PixelRect& r : only)
    if (const render::PixelRect c = render::intersect(r, band); !c.empty()) {
      glScissor(c.x0, c.y0, c.x1 - c.x0, c.y1 - c.y0);
      glClear(GL_COLOR_BUFFER_BIT);
    }
  glDisable(GL_SCISSOR_TEST);
}

}  // namespace app
