#pragma once
// The instruction sets the per-pixel loops (the detector's and the renderer's) are compiled for,
// picked at run time; every path gives the same bits.
#include <stdexcept>
#include <string>
#include <vector>

namespace poleguard {

enum class VectorPath { kBaseline, kAvx2, kAvx512 };

inline const char* toString(VectorPath path) {
  switch (path) {
    case VectorPath::kBaseline: return "baseline (4 lanes)";
    case VectorPath::kAvx2: return "avx2 (8 lanes)";
    case VectorPath::kAvx512: return "avx512 (16 lanes)";
  }
  return "unknown";
}

// Every path up to `best` (the widest a CPU runs), narrowest first.
inline std::vector<VectorPath> pathsUpTo(VectorPath best) {
  std::vector<VectorPath> paths{VectorPath::kBaseline};
  if (best == VectorPath::kAvx2 || best == VectorPath::kAvx512) paths.push_back(VectorPath::kAvx2);
  if (best == VectorPath::kAvx512) paths.push_back(VectorPath::kAvx512);
  return paths;
}

// Throws std::invalid_argument when this CPU (whose widest is `best`) cannot run `path`.
inline void requireRunnable(VectorPath path, VectorPath best) {
  if (static_cast<int>(path) > static_cast<int>(best))
    throw std::invalid_argument(std::string("this CPU cannot run the ") + toString(path) + " path");
}

}  // namespace poleguard

// A region of functions compiled for an instruction set, e.g. POLEGUARD_TARGET_BEGIN("avx2") ...
// POLEGUARD_TARGET_END: GCC takes a target pragma for a region, clang (the fuzz build) an attribute
// on every function in it.
#define POLEGUARD_PRAGMA(x) _Pragma(#x)
#if defined(__clang__)
#define POLEGUARD_TARGET_BEGIN(isa) POLEGUARD_PRAGMA(clang attribute push(__attribute__((target(isa))), apply_to = function))
#define POLEGUARD_TARGET_END POLEGUARD_PRAGMA(clang attribute pop)
#else
#define POLEGUARD_TARGET_BEGIN(isa) POLEGUARD_PRAGMA(GCC push_options) POLEGUARD_PRAGMA(GCC target(isa))
#define POLEGUARD_TARGET_END POLEGUARD_PRAGMA(GCC pop_options)
#endif
