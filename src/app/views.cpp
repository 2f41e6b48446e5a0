#include "app/views.hpp"

#include <algorithm>

namespace app {
namespace {

// One line per view.
constexpr View kViews[] = {
    {"Representations", representation_view_panel, nullptr, nullptr},
};

}  // namespace

std::span<const View> views() { return kViews; }

const View& active_view(const AppState& st) {
  const int n = static_cast<int>(std::size(kViews));
  return kViews[std::clamp(st.view, 0, n - 1)];
}

}  // namespace app
