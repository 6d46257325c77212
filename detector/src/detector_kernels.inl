// The detector's per-row passes, included once per instruction set by obstacle_detector.cpp inside a
// namespace that defines N (lanes), the vector types f32, i32 and u8x16, and widenU16, widenU8 and
// signBits. Everything here is plain per-lane arithmetic, so every copy computes the same numbers.

inline f32 splat(float x) { return f32{} + x; }
inline i32 splat(std::int32_t x) { return i32{} + x; }
inline i32 select(i32 mask, i32 a, i32 b) { return mask ? a : b; }  // element-wise: a where mask is set
inline f32 select(i32 mask, f32 a, f32 b) { return (f32)select(mask, (i32)a, (i32)b); }
template <typename V, typename T>
inline V load(const T* p) {
  V v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

constexpr int kSlots = kNumPixelClassSlots;
static_assert(kSlots == 8, "keys are cell * 8 + class");

// Pass 1, row v: each pixel's class (one byte) and key (cell * 8 + class). Floor pixels take the
// cell their ray meets the floor in (precomputed); obstacle pixels are projected along the normal
// (eq. 5-7), only in groups that hold one; everything else goes to the outside cell.
template <bool kRaw>
inline void classifyRow(const FramePass& p, int v, std::int32_t* keys, std::uint8_t* classes) {
  const std::uint16_t* samples = p.samples + static_cast<std::size_t>(v) * p.width;
  const std::uint16_t* floor_cells = p.floor_cells + static_cast<std::size_t>(v) * p.width;
  // Everything the loop reads goes into locals first: the byte stores below may alias anything, and
  // would otherwise make the compiler reload each parameter for every group.
  const auto r = p.rows[v];
  const int width = p.width;
  const float* column_table = p.column;
  const f32 slope = splat(p.slope), inverse_offset = splat(p.inverse_offset);
  const f32 min_depth = splat(p.min_depth), max_depth = splat(p.max_depth);
  const f32 min_inverse_depth = splat(1.0f / p.max_depth), max_inverse_depth = splat(1.0f / p.min_depth);
  const f32 height0 = splat(r.height0), height_du = splat(r.height_du), offset = splat(p.offset);
  const f32 tau = splat(p.tau), minus_tau = splat(-p.tau), tau_h = splat(p.tau_h);
  const f32 forward0 = splat(r.forward0), forward_du = splat(r.forward_du);
  const f32 left0 = splat(r.left0), left_du = splat(r.left_du);
  const f32 x_min = splat(p.x_min), y_min = splat(p.y_min), num_x = splat(p.num_x), num_y = splat(p.num_y);
  const f32 num_y_cells = splat(p.num_y_cells);
  const i32 outside = splat(p.outside_cell);

  auto group = [=](const std::uint16_t* s_ptr, const std::uint16_t* cell_ptr, const float* column,
                   std::int32_t* key_out, std::uint8_t* class_out) __attribute__((always_inline)) {
    const f32 sample = __builtin_convertvector(widenU16(s_ptr), f32);
    const f32 u_f = load<f32>(column);
    const f32 height_coefficient = height0 + height_du * u_f;  // n . ray
    f32 z, inverse_depth;
    i32 valid, valid_class;
    // With masks of -1: below floor 5, floor 5 - 3 = 2, obstacle 2 + 1 = 3, pass-under 3 + 1 = 4.
    if constexpr (kRaw) {
      // Raw disparity is linear in 1/z. Rather than divide for every pixel, compare h / z = n . ray +
      // d / z with the thresholds times 1/z (1/z > 0); only obstacle pixels need z itself, below.
      inverse_depth = sample * slope + inverse_offset;
      valid = (sample < float(DepthEncoding::kRawNoReading)) & (inverse_depth >= min_inverse_depth) &
              (inverse_depth <= max_inverse_depth);
      const f32 h_over_z = height_coefficient + offset * inverse_depth;
      valid_class = 5 + ((h_over_z >= minus_tau * inverse_depth) & -3) - (h_over_z > tau * inverse_depth) -
                    (h_over_z > tau_h * inverse_depth);
    } else {
      z = sample * 0.001f;
      valid = (z >= min_depth) & (z <= max_depth);
      const f32 h = z * height_coefficient + offset;
      valid_class = 5 + ((h >= minus_tau) & -3) - (h > tau) - (h > tau_h);
    }
    // Invalid pixels are kNoReading (0) here; maskRow() marks the masked ones.
    const i32 cls = valid & valid_class;
    i32 cell = select(cls == int(PixelClass::kFloor), widenU16(cell_ptr), outside);
    const i32 obstacle = cls == int(PixelClass::kObstacle);
    if (signBits(obstacle) != 0) {
      if constexpr (kRaw) {
        // Lanes without depth divide by 1 instead; they are not obstacles.
        z = splat(1.0f) / select(valid, inverse_depth, splat(1.0f));
      }
      // Grid coordinates in cells: the row coefficients already include 1 / cell size.
      const f32 x_cells = z * (forward0 + forward_du * u_f) - x_min;
      const f32 y_cells = z * (left0 + left_du * u_f) - y_min;
      const i32 in_grid = obstacle & (x_cells >= 0.0f) & (x_cells < num_x) & (y_cells >= 0.0f) & (y_cells < num_y);
      // Lanes outside the grid are zeroed (all bits clear is 0.0f), so every conversion is in range.
      const f32 ix = __builtin_convertvector(__builtin_convertvector((f32)((i32)x_cells & in_grid), i32), f32);
      const i32 iy = __builtin_convertvector((f32)((i32)y_cells & in_grid), i32);
      const i32 projected = __builtin_convertvector(ix * num_y_cells, i32) + iy;
      cell = select(obstacle, select(in_grid, projected, outside), cell);
    }
    const i32 key = cell * kSlots + cls;
    std::memcpy(key_out, &key, sizeof key);
    // Narrowing through 16 bits becomes packs; straight to 8 bits GCC extracts lane by lane.
    const auto bytes = __builtin_convertvector(__builtin_convertvector(cls, i16), i8);
    std::memcpy(class_out, &bytes, sizeof bytes);
  };

  int u = 0;
  for (; u + N <= width; u += N) {
    group(samples + u, floor_cells + u, column_table + u, keys + u, classes + u);
  }
  if (u < width) {
    // The last partial group goes through the same code on padded copies.
    const int rest = width - u;
    std::uint16_t s_pad[N] = {}, c_pad[N] = {};
    float col_pad[N] = {};
    std::int32_t key_pad[N];
    std::uint8_t cls_pad[N];
    std::memcpy(s_pad, samples + u, rest * sizeof(std::uint16_t));
    std::memcpy(c_pad, floor_cells + u, rest * sizeof(std::uint16_t));
    std::memcpy(col_pad, column_table + u, rest * sizeof(float));
    group(s_pad, c_pad, col_pad, key_pad, cls_pad);
    std::memcpy(keys + u, key_pad, rest * sizeof(std::int32_t));
    std::memcpy(classes + u, cls_pad, rest);
  }
}

// Pass 1b, row v: invalid pixels inside the calibration mask become kNoReadingMasked (their keys
// stay those of kNoReading; runFramePass moves their count at the end). Returns how many there were.
inline int maskRow(const FramePass& p, int v, std::uint8_t* classes) {
  const std::uint8_t* mask = p.mask + static_cast<std::size_t>(v) * p.mask_stride;
  int masked_invalid = 0;
  for (int u = 0; u < p.width; u += sizeof(u8x16)) {
    const u8x16 now_masked = load<u8x16>(mask + u) & (load<u8x16>(classes + u) == 0);
    const u8x16 updated = load<u8x16>(classes + u) | now_masked;
    std::memcpy(classes + u, &updated, sizeof updated);
    masked_invalid += __builtin_popcountll(byteSignBits(now_masked != 0));
  }
  return masked_invalid;
}

// Pass 2, row v (once rows v - 1 and v + 1 are classified): floor pixels with an unmasked invalid
// pixel among their 8 neighbours become pole pixels (same cell, class kPoleFloor), then each run of
// equal keys is added to its counter. Runs are long, so changes are found N pixels at a time and
// scanned as a 64-bit mask.
inline void finishRow(const FramePass& p, const std::uint8_t* above, std::uint8_t* row, const std::uint8_t* below,
                      std::int32_t* keys) {
  using u8v = u8x16;
  constexpr int kBytes = sizeof(u8v);
  const int width = p.width;
  constexpr auto kNoReading = std::uint8_t(PixelClass::kNoReading);
  constexpr auto kFloor = std::uint8_t(PixelClass::kFloor);
  constexpr auto kToPole = std::uint8_t(PixelClass::kPoleFloor) - kFloor;
  // invalid[1 + u]: column u of the three rows holds an unmasked invalid pixel; invalid[0] and
  // invalid[1 + width] stay 0. Rows are padded, so whole vectors may be read past the width.
  std::uint8_t* invalid = p.invalid + 1;
  std::uint8_t* poles = p.poles;
  std::uint32_t* counts = p.counts;
  for (int u = 0; u < width; u += kBytes) {
    const u8v any = (load<u8v>(above + u) == kNoReading) | (load<u8v>(row + u) == kNoReading) |
                    (load<u8v>(below + u) == kNoReading);
    std::memcpy(invalid + u, &any, sizeof any);
  }
  invalid[width] = 0;
  u8v any_pole{};
  for (int u = 0; u < width; u += kBytes) {
    const u8v near = load<u8v>(invalid + u - 1) | load<u8v>(invalid + u) | load<u8v>(invalid + u + 1);
    const u8v pole = near & (load<u8v>(row + u) == kFloor) & kToPole;
    const u8v updated = load<u8v>(row + u) + pole;
    std::memcpy(row + u, &updated, sizeof updated);
    std::memcpy(poles + u, &pole, sizeof pole);
    any_pole |= pole;
  }
  std::uint64_t pole_words[sizeof(u8v) / 8];
  std::memcpy(pole_words, &any_pole, sizeof pole_words);
  std::uint64_t has_poles = 0;
  for (std::uint64_t w : pole_words) has_poles |= w;
  // Most rows hold no pole: then the keys stay as they are. (Padding past the width may have pole
  // bytes; they are never added to a key.)
  if (has_poles != 0) {
    const int whole = width - width % N;
    for (int u = 0; u < whole; u += N) {
      const i32 k = load<i32>(keys + u) + widenU8(poles + u);
      std::memcpy(keys + u, &k, sizeof k);
    }
    for (int u = whole; u < width; ++u) keys[u] += poles[u];
  }

  std::int32_t run_key = keys[0];
  int run_start = 0;
  auto consume = [&](std::uint64_t bits, int block) __attribute__((always_inline)) {
    while (bits != 0) {
      const int u = block + __builtin_ctzll(bits);
      bits &= bits - 1;
      counts[run_key] += static_cast<std::uint32_t>(u - run_start);
      run_key = keys[u];
      run_start = u;
    }
  };
  // Blocks of 64 pixels from u = 1, each N-lane group setting its N bits.
  static_assert(64 % N == 0);
  std::uint64_t bits = 0;
  int block = 1;
  int u = 1;
  for (; u + N <= width; u += N) {
    if (u - block == 64) {
      consume(bits, block);
      bits = 0;
      block = u;
    }
    const i32 differs = load<i32>(keys + u) != load<i32>(keys + u - 1);
    bits |= static_cast<std::uint64_t>(signBits(differs)) << (u - block);
  }
  for (; u < width; ++u) {
    if (u - block == 64) {
      consume(bits, block);
      bits = 0;
      block = u;
    }
    bits |= static_cast<std::uint64_t>(keys[u] != keys[u - 1]) << (u - block);
  }
  consume(bits, block);
  counts[run_key] += static_cast<std::uint32_t>(width - run_start);
}

inline void runFramePass(const FramePass& p) {
  const int width = p.width, height = p.height;
  auto key_row = [&](int v) __attribute__((always_inline)) { return p.keys + static_cast<std::size_t>(v % 3) * width; };
  auto class_row = [&](int v) __attribute__((always_inline)) {
    return p.classes + static_cast<std::size_t>(v % 3) * p.class_stride;
  };
  const std::uint8_t* edge_row = p.classes + 3 * static_cast<std::size_t>(p.class_stride);
  std::int64_t masked_invalid = 0;
  for (int v = 0; v <= height; ++v) {
    if (v < height) {
      if (p.raw) classifyRow<true>(p, v, key_row(v), class_row(v));
      else classifyRow<false>(p, v, key_row(v), class_row(v));
      if (p.masked_rows[v]) masked_invalid += maskRow(p, v, class_row(v));
    }
    if (v == 0) continue;
    const int done = v - 1;  // row done is final now that the row below it is classified
    std::uint8_t* row = class_row(done);
    finishRow(p, done > 0 ? class_row(done - 1) : edge_row, row, done + 1 < height ? class_row(done + 1) : edge_row,
              key_row(done));
    if (p.classes_out) std::memcpy(p.classes_out + static_cast<std::size_t>(done) * width, row, width);
  }
  const std::size_t outside = static_cast<std::size_t>(p.outside_cell) * kSlots;
  p.counts[outside + int(PixelClass::kNoReading)] -= static_cast<std::uint32_t>(masked_invalid);
  p.counts[outside + int(PixelClass::kNoReadingMasked)] += static_cast<std::uint32_t>(masked_invalid);
}
