// One colour per option, the same wherever options are shown (RViz markers,
// bench/antpush_options.sh's plots): matplotlib's tab10, which stays apart
// for the colour-blind in its first four.
#pragma once

#include <array>

namespace hairl {

struct Colour {
  float r, g, b;
};

inline constexpr std::array<Colour, 8> kOptionColours = {{
    {0.122f, 0.467f, 0.706f},  // #1f77b4 blue
    {1.000f, 0.498f, 0.055f},  // #ff7f0e orange
    {0.173f, 0.627f, 0.173f},  // #2ca02c green
    {0.839f, 0.153f, 0.157f},  // #d62728 red
    {0.580f, 0.404f, 0.741f},  // #9467bd purple
    {0.549f, 0.337f, 0.294f},  // #8c564b brown
    {0.890f, 0.467f, 0.761f},  // #e377c2 pink
    {0.498f, 0.498f, 0.498f},  // #7f7f7f grey
}};

// Option `option`'s colour; options past the palette reuse it.
inline Colour option_colour(int option) {
  return kOptionColours[static_cast<size_t>(option) % kOptionColours.size()];
}

}  // namespace hairl
