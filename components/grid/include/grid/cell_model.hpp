#pragma once
// How one observation changes one cell (tinySLAM improvements paper, section III).
// A cell holds an occupancy probability in [0, 1] (0.5 = unknown) and an observation count.
#include <cstdint>
#include <limits>

namespace ddslam::grid {

// Which update rule the grid applies.
enum class CellModel {
  kBase,      // original tinySLAM: p <- (1 - q) p + q v (order-dependent)
  kModified,  // paper Eq. 2: the mean of all effective values v_eff = 0.5 + (v - 0.5) q (order-independent)
};

// Original tinySLAM cell update: p_{n+1} = (1 - q) p_n + q v.
inline float UpdateBaseCell(float probability, float value, float quality) {
  return (1.0f - quality) * probability + quality * value;
}

// Paper Eq. 2: the effective value of an observation of quality q.
inline float EffectiveValue(float value, float quality) { return 0.5f + (value - 0.5f) * quality; }

// Modified model: the running mean of effective values; `count` is the number already averaged
// (it saturates, after which each new value has weight 1/65536).
inline float UpdateModifiedCell(float mean, uint16_t& count, float value, float quality) {
  const float v = EffectiveValue(value, quality);
  if (count < std::numeric_limits<uint16_t>::max()) ++count;
  return count == 1 ? v : mean + (v - mean) / static_cast<float>(count);
}

}  // namespace ddslam::grid
