// Numbers quoted in messages: as the user would write them ("40", "39.999", "597.688"), not "%f" noise.
#pragma once

#include "core/text.hpp"

namespace vrg::optics {

using vrg::short_number;  // core/text.hpp

}  // namespace vrg::optics
