#pragma once
// The comparison view (slide "Criteria for Orientation Formats"): the table of
// `orientlab compare`, measured live on this machine by the calculator's own code
// (measure/criteria.hpp — not measured a second way here), each cell with a bar scaled to its
// criterion's worst value. Measuring takes ~0.3 s, so it runs in the background.
#include <future>
#include <memory>

#include "app/lecture/view.hpp"
#include "measure/criteria.hpp"

struct ImDrawList;
struct ImFont;

namespace app::lecture {

class ComparisonView : public View {
 public:
  const char* id() const override { return "comparison"; }
  const char* title() const override { return "Comparison table"; }
  void enter(AppState& st) override;
  bool set_up(AppState& st, const ViewSetup& s) override;
  void update(AppState& st) override;
  void panel(AppState& st) override;
  std::vector<Tile> tiles(const AppState& st, int width, int height) const override;
  std::vector<std::string> mouse_hints() const override;  // a drag turns the one orientation shown
  void state(nlohmann::json& out) const override;

  // The comparison step: the table itself across the 3D view in large type, beside one airplane
  // (draw_table: host.cpp's overlay), rather than the four formats' tiles.
  bool table_in_view = false;
  static constexpr double kTableTileShare = 0.34;  // of the view's width: the airplane's tile
  // The table in the box x0..x1, y0..y1 (window coordinates), its text `size` px (em); returns the
  // height it took (0: not measured yet).
  float draw_table(ImDrawList* dl, ImFont* font, float size, float x0, float y0, float x1, float y1) const;

  void measure();                        // starts a measurement (if none is running)
  bool ready() const { return result_ != nullptr; }
  void wait();                           // blocks until the running measurement is done (tests)
  const measure::Comparison* result() const { return result_.get(); }

 private:
  std::future<measure::Comparison> pending_;
  std::shared_ptr<const measure::Comparison> result_;
  // With --fixed-dt (reproducible frames) the table is computed at once and its ns rows are left
  // out: a time measured on a busy machine differs run to run, the counted figures do not.
  bool timed_ = true;
};

}  // namespace app::lecture
