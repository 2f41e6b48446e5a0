// Every view, in the selector's order (the first is the one the app opens in). Adding a view: its
// files in this folder (src/app/CMakeLists.txt picks them up), one line here.
#include "app/lecture/comparison.hpp"
#include "app/lecture/euler_steps.hpp"
#include "app/lecture/explore.hpp"
#include "app/lecture/integration.hpp"
#include "app/lecture/interpolation.hpp"
#include "app/lecture/negation.hpp"
#include "app/lecture/quaternion.hpp"
#include "app/lecture/rotation_between.hpp"
#include "app/lecture/view.hpp"

namespace app::lecture {

std::vector<std::unique_ptr<View>> make_views() {
  std::vector<std::unique_ptr<View>> v;
  v.push_back(std::make_unique<ExploreView>());
  v.push_back(std::make_unique<InterpolationView>());
  v.push_back(std::make_unique<IntegrationView>());
  v.push_back(std::make_unique<RotationBetweenView>());
  v.push_back(std::make_unique<QuaternionView>());
  v.push_back(std::make_unique<ComparisonView>());
  v.push_back(std::make_unique<EulerStepsView>());
  v.push_back(std::make_unique<NegationView>());
  return v;
}

}  // namespace app::lecture
