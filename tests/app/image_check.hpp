#pragma once
// Image comparison for the app tests: the very code tests/render's golden tests use, so thresholds
// mean the same thing across the suite.

#include "../render/image_compare.hpp"

namespace orrery::app_testing {

using render::testing::compare_images;
using render::testing::ImageDiff;

} // namespace orrery::app_testing
