#pragma once
// The panels' and the views' ImGui helpers, one header per job: colours, text, number formatting,
// sliders, the gimbal wording, rows that fit.
#include "app/gimbal_wording.hpp"
#include "app/number_text.hpp"
#include "app/ui_colors.hpp"
#include "app/ui_sliders.hpp"
#include "app/ui_text.hpp"
#include "app/ui_wrapping.hpp"
