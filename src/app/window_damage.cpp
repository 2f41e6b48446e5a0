#include "app/window_damage.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

namespace app {
namespace {

// A bijective 64-bit mixer (splitmix64's finaliser): hash = mix(hash ^ value) depends on the order
// of the values, as the pixels do on the order of what is drawn.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

std::uint64_t hash_words(const void* data, std::size_t bytes, std::uint64_t h) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < bytes; i += 4) {
    std::uint32_t w = 0;
    std::memcpy(&w, p + i, std::min<std::size_t>(4, bytes - i));
    h = mix(h ^ w);
  }
  return h;
}

std::uint64_t hash_clip(const render::PixelRect& s, ImTextureID texture) {
  const std::uint64_t words[5] = {static_cast<std::uint64_t>(s.x0), static_cast<std::uint64_t>(s.y0),
                                  static_cast<std::uint64_t>(s.x1), static_cast<std::uint64_t>(s.y1),
                                  reinterpret_cast<std::uintptr_t>(texture)};
  return hash_words(words, sizeof words, 0x5eed);
}

using Triangle = std::array<const ImDrawVert*, 3>;

// Triangle i (its first index) of a command.
Triangle triangle(const ImDrawList& list, const ImDrawCmd& cmd, unsigned i) {
  Triangle v{};
  for (int k = 0; k < 3; ++k)
    v[static_cast<std::size_t>(k)] =
        &list.VtxBuffer[static_cast<int>(cmd.VtxOffset + list.IdxBuffer[static_cast<int>(cmd.IdxOffset + i + static_cast<unsigned>(k))])];
  return v;
}

// The pixels whose centres a triangle can cover (conservative), in GL rows of a framebuffer h tall.
render::PixelRect reach_of(const Triangle& v, float h) {
  float x0 = v[0]->pos.x, x1 = x0, y0 = v[0]->pos.y, y1 = y0;
  for (const ImDrawVert* p : v) {
    x0 = std::min(x0, p->pos.x), x1 = std::max(x1, p->pos.x);
    y0 = std::min(y0, p->pos.y), y1 = std::max(y1, p->pos.y);
  }
  return {static_cast<int>(std::floor(x0)), static_cast<int>(std::floor(h - y1)), static_cast<int>(std::floor(x1)) + 1,
          static_cast<int>(std::floor(h - y0)) + 1};
}

long long added_area(const render::PixelRect& a, const render::PixelRect& b) {
  return render::unite(a, b).area() - a.area() - b.area();
}

}  // namespace

bool drawable_in_parts(const ImDrawData& data, int width, int height) {
  if (data.FramebufferScale.x != 1.0f || data.FramebufferScale.y != 1.0f || data.DisplayPos.x != 0.0f ||
      data.DisplayPos.y != 0.0f || data.DisplaySize.x != static_cast<float>(width) ||
      data.DisplaySize.y != static_cast<float>(height))
    return false;
  for (int l = 0; l < data.CmdListsCount; ++l)
    for (const ImDrawCmd& cmd : data.CmdLists[l]->CmdBuffer)
      if (cmd.UserCallback != nullptr) return false;
  return true;
}

std::uint64_t base_tag(int kind, const render::PixelRect& where, std::uint32_t colour) {
  const std::uint32_t words[6] = {static_cast<std::uint32_t>(kind), static_cast<std::uint32_t>(where.x0),
                                  static_cast<std::uint32_t>(where.y0), static_cast<std::uint32_t>(where.x1),
                                  static_cast<std::uint32_t>(where.y1), colour};
  return hash_words(words, sizeof words, 0xba5e);
}

render::PixelRect clip_as_drawn(float x0, float y0, float x1, float y1, int fb_height) {
  if (x1 <= x0 || y1 <= y0) return {};
  // As imgui_impl_opengl3.cpp: glScissor((int)min.x, (int)(fb_height - max.y), (int)(max.x - min.x), (int)(max.y - min.y)).
  const int sx = static_cast<int>(x0), sy = static_cast<int>(static_cast<float>(fb_height) - y1);
  return {sx, sy, sx + static_cast<int>(x1 - x0), sy + static_cast<int>(y1 - y0)};
}

void WindowDamage::begin(int width, int height) {
  if (width != width_ || height != height_) {
    width_ = width;
    height_ = height;
    cols_ = (width + kCell - 1) / kCell;
    rows_ = (height + kCell - 1) / kCell;
    before_.assign(static_cast<std::size_t>(cols_) * rows_, 0);
    all_ = true;
  }
  now_.assign(static_cast<std::size_t>(cols_) * rows_, 0);
  marked_.assign(now_.size(), 0);
}

void WindowDamage::mix_into(int col0, int row0, int col1, int row1, std::uint64_t value) {
  col0 = std::max(col0, 0), row0 = std::max(row0, 0);
  col1 = std::min(col1, cols_ - 1), row1 = std::min(row1, rows_ - 1);
  for (int r = row0; r <= row1; ++r)
    for (int c = col0; c <= col1; ++c) {
      std::uint64_t& h = now_[static_cast<std::size_t>(r) * cols_ + c];
      h = mix(h ^ value);
    }
}

void WindowDamage::add_base(const render::PixelRect& r, std::uint64_t tag) {
  const render::PixelRect in = render::intersect(r, {0, 0, width_, height_});
  if (in.empty()) return;
  mix_into(in.x0 / kCell, in.y0 / kCell, (in.x1 - 1) / kCell, (in.y1 - 1) / kCell, mix(tag));
}

void WindowDamage::mark(const render::PixelRect& r) {
  const render::PixelRect in = render::intersect(r, {0, 0, width_, height_});
  if (in.empty()) return;
  for (int row = in.y0 / kCell; row <= (in.y1 - 1) / kCell; ++row)
    for (int col = in.x0 / kCell; col <= (in.x1 - 1) / kCell; ++col) marked_[static_cast<std::size_t>(row) * cols_ + col] = 1;
}

void WindowDamage::add_ui(const ImDrawData& data) {
  const float h = static_cast<float>(height_);
  for (int l = 0; l < data.CmdListsCount; ++l) {
    const ImDrawList& list = *data.CmdLists[l];
    for (const ImDrawCmd& cmd : list.CmdBuffer) {
      if (cmd.UserCallback != nullptr) continue;  // (none in this app; the caller draws all if so)
      const render::PixelRect s = clip_as_drawn(cmd.ClipRect.x, cmd.ClipRect.y, cmd.ClipRect.z, cmd.ClipRect.w, height_);
      if (s.empty()) continue;
      const std::uint64_t clip_hash = hash_clip(s, cmd.TextureId);
      for (unsigned i = 0; i + 2 < cmd.ElemCount; i += 3) {
        const Triangle v = triangle(list, cmd, i);
        const render::PixelRect in = render::intersect(reach_of(v, h), render::intersect(s, {0, 0, width_, height_}));
        if (in.empty()) continue;
        std::uint64_t t = clip_hash;
        for (const ImDrawVert* p : v) {
          t = hash_words(&p->pos, sizeof p->pos, t);
          t = hash_words(&p->uv, sizeof p->uv, t);
          t = mix(t ^ p->col);
        }
        mix_into(in.x0 / kCell, in.y0 / kCell, (in.x1 - 1) / kCell, (in.y1 - 1) / kCell, t);
      }
    }
  }
}

std::vector<render::PixelRect> WindowDamage::finish() {
  std::vector<render::PixelRect> rects;
  if (all_) {
    all_ = false;
    before_ = now_;
    if (width_ > 0 && height_ > 0) rects.push_back({0, 0, width_, height_});
    return rects;
  }
  // Runs of changed cells per row, then runs of rows with the same span merged.
  std::vector<render::PixelRect> open;  // spans of the row below, still growing upwards
  for (int r = 0; r < rows_; ++r) {
    std::vector<render::PixelRect> row;
    for (int c = 0; c < cols_;) {
      const auto changed = [&](int col) {
        const std::size_t i = static_cast<std::size_t>(r) * cols_ + col;
        return marked_[i] != 0 || now_[i] != before_[i];
      };
      if (!changed(c)) {
        ++c;
        continue;
      }
      int end = c;
      while (end < cols_ && changed(end)) ++end;
      row.push_back({c * kCell, r * kCell, std::min(end * kCell, width_), std::min((r + 1) * kCell, height_)});
      c = end;
    }
    std::vector<render::PixelRect> next;
    for (render::PixelRect& span : row) {
      const auto same = std::find_if(open.begin(), open.end(),
                                     [&](const render::PixelRect& o) { return o.x0 == span.x0 && o.x1 == span.x1; });
      if (same != open.end()) {
        span.y0 = same->y0;
        open.erase(same);
      }
      next.push_back(span);
    }
    rects.insert(rects.end(), open.begin(), open.end());  // spans that stopped growing
    open = std::move(next);
  }
  rects.insert(rects.end(), open.begin(), open.end());
  before_ = now_;
  return merge_rects(std::move(rects), kMaxRects);
}

std::vector<render::PixelRect> merge_rects(std::vector<render::PixelRect> rects, std::size_t max) {
  while (rects.size() > std::max<std::size_t>(max, 1)) {
    std::size_t bi = 0, bj = 1;
    long long best = added_area(rects[0], rects[1]);
    for (std::size_t i = 0; i < rects.size(); ++i)
      for (std::size_t j = i + 1; j < rects.size(); ++j)
        if (const long long a = added_area(rects[i], rects[j]); a < best) best = a, bi = i, bj = j;
    render::PixelRect merged = render::unite(rects[bi], rects[bj]);
    rects.erase(rects.begin() + static_cast<std::ptrdiff_t>(bj));
    rects.erase(rects.begin() + static_cast<std::ptrdiff_t>(bi));
    // Absorb whatever the union now overlaps, until none does: the rectangles must stay apart
    // (a pixel in two would get the UI drawn over it twice).
    for (bool grew = true; grew;) {
      grew = false;
      for (std::size_t k = 0; k < rects.size(); ++k)
        if (!render::intersect(merged, rects[k]).empty()) {
          merged = render::unite(merged, rects[k]);
          rects.erase(rects.begin() + static_cast<std::ptrdiff_t>(k));
          grew = true;
          break;
        }
    }
    rects.push_back(merged);
  }
  return rects;
}

DrawDataClip::DrawDataClip(ImDrawData& data, const std::vector<render::PixelRect>& parts, int fb_height)
    : data_(data), kept_(static_cast<std::size_t>(data.CmdListsCount)) {
  const float h = static_cast<float>(fb_height);
  for (int l = 0; l < data.CmdListsCount; ++l) {
    ImDrawList& list = *data.CmdLists[l];
    ImVector<ImDrawCmd> pieces;
    ImVector<ImDrawIdx> indices;  // each piece's triangles: only those reaching its part
    for (const ImDrawCmd& cmd : list.CmdBuffer) {
      if (cmd.UserCallback != nullptr) {  // (not clipped: callers draw whole frames when there are any)
        pieces.push_back(cmd);
        continue;
      }
      const render::PixelRect s = clip_as_drawn(cmd.ClipRect.x, cmd.ClipRect.y, cmd.ClipRect.z, cmd.ClipRect.w, fb_height);
      for (const render::PixelRect& part : parts) {
        const render::PixelRect in = render::intersect(s, part);
        if (in.empty()) continue;
        ImDrawCmd piece = cmd;
        // Whole pixels, so the backend's truncation gives back exactly `in`.
        piece.ClipRect = ImVec4(static_cast<float>(in.x0), h - static_cast<float>(in.y1), static_cast<float>(in.x1),
                                h - static_cast<float>(in.y0));
        // Only the triangles reaching the part, in their order: one outside cannot touch its pixels,
        // and the backend would set up every triangle of the command again for each part.
        piece.IdxOffset = static_cast<unsigned>(indices.Size);
        for (unsigned i = 0; i + 2 < cmd.ElemCount; i += 3)
          if (!render::intersect(reach_of(triangle(list, cmd, i), h), in).empty())
            for (unsigned k = 0; k < 3; ++k) indices.push_back(list.IdxBuffer[static_cast<int>(cmd.IdxOffset + i + k)]);
        piece.ElemCount = static_cast<unsigned>(indices.Size) - piece.IdxOffset;
        if (piece.ElemCount > 0) pieces.push_back(piece);
      }
    }
    Kept& kept = kept_[static_cast<std::size_t>(l)];
    kept.commands.swap(list.CmdBuffer);
    kept.indices.swap(list.IdxBuffer);
    list.CmdBuffer.swap(pieces);
    list.IdxBuffer.swap(indices);
  }
}

DrawDataClip::~DrawDataClip() {
  for (int l = 0; l < data_.CmdListsCount; ++l) {
    Kept& kept = kept_[static_cast<std::size_t>(l)];
    data_.CmdLists[l]->CmdBuffer.swap(kept.commands);
    data_.CmdLists[l]->IdxBuffer.swap(kept.indices);
  }
}

}  // namespace app
