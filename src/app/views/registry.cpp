// Every lecture view, in the selector's order. Adding a view: its files in this folder, one line here.
#include "app/views/integration.hpp"
#include "app/views/interpolation.hpp"
#include "app/views/view.hpp"

namespace app::views {

std::vector<std::unique_ptr<View>> make_views() {
  std::vector<std::unique_ptr<View>> v;
  v.push_back(std::make_unique<InterpolationView>());
  v.push_back(std::make_unique<IntegrationView>());
  return v;
}

}  // namespace app::views
