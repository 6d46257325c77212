// The detector's per-row passes, included once per instruction set by obstacle_detector.cpp inside a
// namespace that defines N (lanes), the vector types f32 and i32, and widenU16, signBits and
// compressStore. Everything here is plain per-lane arithmetic, so every copy computes the same numbers.
//
// A row is classified into bit planes, one bit a pixel in 64-bit words: valid depth, and above -tau,
// above tau and above tau_h. Every class is a combination of these, so counting a class over a
// stretch of a row is a popcount. Floor and pole pixels go to the cell their ray meets the floor in,
// which depends on the pixel only: each row is cut once (at preparation) into runs of one floor cell,
// and a frame's floor count in a cell is the number of floor bits in the run. Only obstacle pixels
// need their own cell, from their depth: they are projected in the groups that hold one, and their
// keys (cell * 8 + class) are collected in pixel order and counted in runs.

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
static_assert(64 % N == 0, "a word holds whole groups");

inline int popcount(std::uint64_t w) { return __builtin_popcountll(w); }

// Adds each run of equal keys in keys[0, n) to its counter; keys[n, n + N) must be readable.
inline void addKeyRuns(const std::int32_t* keys, int n, std::uint32_t* counts) {
  if (n == 0) return;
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
  // Blocks of 64 keys from index 1, each N-lane group setting its N bits.
  std::uint64_t bits = 0;
  int block = 1;
  int u = 1;
  for (; u + N <= n; u += N) {
    if (u - block == 64) {
      consume(bits, block);
      bits = 0;
      block = u;
    }
    const i32 differs = load<i32>(keys + u) != load<i32>(keys + u - 1);
    bits |= static_cast<std::uint64_t>(signBits(differs)) << (u - block);
  }
  for (; u < n; ++u) {
    if (u - block == 64) {
      consume(bits, block);
      bits = 0;
      block = u;
    }
    bits |= static_cast<std::uint64_t>(keys[u] != keys[u - 1]) << (u - block);
  }
  consume(bits, block);
  counts[run_key] += static_cast<std::uint32_t>(n - run_start);
}

// Stores one group's lane bits (lanes u .. u + N - 1) into a plane. Groups of 8 or 16 lanes are whole
// bytes; 4-lane groups are OR-ed into their word, which the row's first group clears.
inline void storeGroupBits(std::uint64_t* plane, int u, unsigned bits) {
  if constexpr (N == 16) {
    const auto b = static_cast<std::uint16_t>(bits);
    std::memcpy(reinterpret_cast<char*>(plane) + u / 8, &b, sizeof b);
  } else if constexpr (N == 8) {
    const auto b = static_cast<std::uint8_t>(bits);
    std::memcpy(reinterpret_cast<char*>(plane) + u / 8, &b, sizeof b);
  } else {
    std::uint64_t& word = plane[u / 64];
    if (u % 64 == 0) word = 0;
    word |= std::uint64_t(bits) << (u % 64);
  }
}

// Pass 1, row v: the row's bit planes, and its obstacle pixels counted in their cells.
//
// Raw 11-bit samples s are classified without computing depth: with 1/z = slope s + offset, a pixel
// is higher than theta above the floor when z (n . ray) + d > theta, i.e. (z > 0) when
// n . ray + (d - theta)(slope s + offset) > 0, which along a row is sign * s > a + b u: per row, a
// threshold linear in u for each of -tau, tau and tau_h (see prepareEncoding). Millimetre samples are
// classified by s (n . ray) against 1000 (theta - d). Valid depth is a range of samples.
enum class SampleKind { kMillimetres, kRaw, kRawOneSign };  // kRawOneSign: the three signs are equal

template <SampleKind kKind>
inline void classifyRow(const FramePass& p, int v, RowPlanes planes) {
  constexpr bool kRaw = kKind != SampleKind::kMillimetres;
  const std::uint16_t* samples = p.samples + static_cast<std::size_t>(v) * p.width;
  // Everything the loop reads goes into locals first: the stores below may alias anything, and
  // would otherwise make the compiler reload each parameter for every group.
  const auto r = p.rows[v];
  const int width = p.width, words = p.words;
  const float* column_table = p.column;
  const std::uint64_t* mask = p.mask_bits + static_cast<std::size_t>(v) * words;
  std::int32_t* obstacle_keys = p.obstacle_keys;
  const f32 valid_min = splat(p.valid_min_sample), valid_max = splat(p.valid_max_sample);
  const f32 slope = splat(p.slope), inverse_offset = splat(p.inverse_offset), milli = splat(0.001f);
  const f32 forward0 = splat(r.forward0), forward_du = splat(r.forward_du);
  const f32 left0 = splat(r.left0), left_du = splat(r.left_du);
  const f32 x_min = splat(p.x_min), y_min = splat(p.y_min), num_x = splat(p.num_x), num_y = splat(p.num_y);
  const f32 num_y_cells = splat(p.num_y_cells);
  const i32 outside = splat(p.outside_cell);
  // Raw: sign * s > a + b u for each threshold. Millimetres: s (n . ray) > limit.
  f32 sign[3], a[3], b[3], limit[3];
  for (int i = 0; i < 3; ++i) {
    if constexpr (kRaw) {
      const auto& t = p.raw_rows[v].threshold[i];
      sign[i] = splat(p.raw_sign[i]);
      a[i] = splat(t.a);
      b[i] = splat(t.b);
    } else {
      limit[i] = splat(p.millimetre_limit[i]);
    }
  }
  const f32 height0 = splat(r.height0), height_du = splat(r.height_du);
  int num_obstacles = 0;

  // `live`: the lanes that are pixels of the row (all but in the padded last group).
  auto group = [&](const std::uint16_t* s_ptr, const float* column, int u, unsigned live) __attribute__((always_inline)) {
    const f32 sample = __builtin_convertvector(widenU16(s_ptr), f32);
    const f32 u_f = load<f32>(column);
    const unsigned valid = geBits(sample, valid_min) & leBits(sample, valid_max) & live;
    unsigned above_minus_tau, above_tau, above_tau_h;
    if constexpr (kKind == SampleKind::kRawOneSign) {
      const f32 signed_sample = sign[0] * sample;
      above_minus_tau = geBits(signed_sample, a[0] + b[0] * u_f);
      above_tau = gtBits(signed_sample, a[1] + b[1] * u_f);
      above_tau_h = gtBits(signed_sample, a[2] + b[2] * u_f);
    } else if constexpr (kRaw) {
      above_minus_tau = geBits(sign[0] * sample, a[0] + b[0] * u_f);
      above_tau = gtBits(sign[1] * sample, a[1] + b[1] * u_f);
      above_tau_h = gtBits(sign[2] * sample, a[2] + b[2] * u_f);
    } else {
      const f32 scaled_height = sample * (height0 + height_du * u_f);  // 1000 (h - d)
      above_minus_tau = geBits(scaled_height, limit[0]);
      above_tau = gtBits(scaled_height, limit[1]);
      above_tau_h = gtBits(scaled_height, limit[2]);
    }
    storeGroupBits(planes.valid, u, valid);
    storeGroupBits(planes.above_minus_tau, u, above_minus_tau);
    storeGroupBits(planes.above_tau, u, above_tau);
    storeGroupBits(planes.above_tau_h, u, above_tau_h);
    const unsigned obstacle_lanes = valid & above_tau & ~above_tau_h;
    if (obstacle_lanes != 0) {
      f32 z;
      if constexpr (kRaw) {
        z = splat(1.0f) / (sample * slope + inverse_offset);  // lanes without depth are not obstacles
      } else {
        z = sample * milli;
      }
      // Grid coordinates in cells: the row coefficients already include 1 / cell size.
      const f32 x_cells = z * (forward0 + forward_du * u_f) - x_min;
      const f32 y_cells = z * (left0 + left_du * u_f) - y_min;
      const i32 in_grid = (x_cells >= 0.0f) & (x_cells < num_x) & (y_cells >= 0.0f) & (y_cells < num_y);
      // Lanes outside the grid are zeroed (all bits clear is 0.0f), so every conversion is in range.
      const f32 ix = __builtin_convertvector(__builtin_convertvector((f32)((i32)x_cells & in_grid), i32), f32);
      const i32 iy = __builtin_convertvector((f32)((i32)y_cells & in_grid), i32);
      const i32 projected = __builtin_convertvector(ix * num_y_cells, i32) + iy;
      const i32 key = select(in_grid, projected, outside) * kSlots + int(PixelClass::kObstacle);
      num_obstacles += compressStore(key, obstacle_lanes, obstacle_keys + num_obstacles);
    }
  };

  int u = 0;
  for (; u + N <= width; u += N) group(samples + u, column_table + u, u, (1u << N) - 1);
  if (u < width) {
    // The last partial group goes through the same code on padded copies.
    const int rest = width - u;
    std::uint16_t s_pad[N] = {};
    float col_pad[N] = {};
    std::memcpy(s_pad, samples + u, rest * sizeof(std::uint16_t));
    std::memcpy(col_pad, column_table + u, rest * sizeof(float));
    group(s_pad, col_pad, u, (1u << rest) - 1);
    u += N;
  }
  // Whole words: groups past the width leave their bits clear.
  for (; u < 64 * words; u += N) {
    for (std::uint64_t* plane : {planes.valid, planes.above_minus_tau, planes.above_tau, planes.above_tau_h})
      storeGroupBits(plane, u, 0);
  }
  // Planes hold valid pixels only.
  for (int k = 0; k < words; ++k) {
    const std::uint64_t valid = planes.valid[k];
    planes.above_minus_tau[k] &= valid;
    planes.above_tau[k] &= valid;
    planes.above_tau_h[k] &= valid;
    planes.unmasked_invalid[k] = ~valid & ~mask[k] & p.live_bits[k];
  }
  addKeyRuns(obstacle_keys, num_obstacles, p.counts);
}

// Pass 1b, row v (once rows v - 1 and v are classified): the row's pole sources. With 3 x 3 blocks,
// a source is an unmasked invalid pixel that is the bottom of 3 such pixels in its column (the
// planes chain: this row and the row above), in a row of 3 such columns: a region of no reading of
// at least 3 x 3 pixels, where a specular object meets the floor below it or beside it. Scattered
// drop-out (a glossy floor) makes such a block with a chance of its share to the 9th power.
inline void markPoleSources(const FramePass& p, const RowPlanes& above, const RowPlanes& row) {
  const int words = p.words;
  if (!p.pole_sources_in_blocks) {
    std::memcpy(row.pole_source, row.unmasked_invalid, static_cast<std::size_t>(words) * sizeof(std::uint64_t));
    return;
  }
  std::uint64_t* tall = row.pole_source;  // first the columns of 3, then the sources, in place
  for (int k = 0; k < words; ++k) {
    row.invalid_two_rows[k] = row.unmasked_invalid[k] & above.unmasked_invalid[k];
    tall[k] = row.unmasked_invalid[k] & above.invalid_two_rows[k];
  }
  // Bit u of word k is pixel 64 k + u. start: pixels u with u, u + 1 and u + 2 tall (bits from the
  // next word shift in at the top); a source is any pixel of such a run (bits from the previous
  // word's starts shift in at the bottom). Ascending, each word's start is kept for the next.
  std::uint64_t previous_start = 0;
  for (int k = 0; k < words; ++k) {
    const std::uint64_t t = tall[k];
    const std::uint64_t next = k + 1 < words ? tall[k + 1] : 0;
    const std::uint64_t start = t & ((t >> 1) | (next << 63)) & ((t >> 2) | (next << 62));
    tall[k] = start | (start << 1) | (previous_start >> 63) | (start << 2) | (previous_start >> 62);
    previous_start = start;
  }
}

// Pass 2, row v (once rows v - 1 and v + 1 have their pole sources): floor pixels with a pole source
// among their 8 neighbours become pole pixels; then the floor and pole pixels are counted in
// the row's floor-cell runs, and the rest in totals.
inline void finishRow(const FramePass& p, int v, const RowPlanes& above, const RowPlanes& row,
                      const RowPlanes& below, RowTotals& totals) {
  const int words = p.words;
  RowTotals sum = totals;  // in locals: the stores below might alias it
  std::uint64_t* floor = p.floor_bits;
  std::uint64_t* pole = p.pole_bits;
  std::uint64_t any_floor = 0, any_pole = 0;
  std::uint64_t previous_near = 0;
  std::uint64_t near = above.pole_source[0] | row.pole_source[0] | below.pole_source[0];
  const std::uint64_t* mask = p.mask_bits + static_cast<std::size_t>(v) * words;
  for (int k = 0; k < words; ++k) {
    const std::uint64_t next_near =
        k + 1 < words ? above.pole_source[k + 1] | row.pole_source[k + 1] | below.pole_source[k + 1] : 0;
    // The 8-neighbourhood: the three rows' source columns, spread one pixel left and right.
    const std::uint64_t spread = near | (near << 1) | (previous_near >> 63) | (near >> 1) | (next_near << 63);
    const std::uint64_t floor_like = row.above_minus_tau[k] & ~row.above_tau[k];
    const std::uint64_t poles = floor_like & spread & p.pole_enable;
    floor[k] = floor_like & ~poles;
    pole[k] = poles;
    any_floor |= floor_like;
    any_pole |= poles;
    const std::uint64_t invalid = ~row.valid[k] & p.live_bits[k];
    sum.no_reading += popcount(invalid & ~mask[k]);
    sum.no_reading_masked += popcount(invalid & mask[k]);
    sum.pass_under += popcount(row.above_tau_h[k]);
    sum.below_floor += popcount(row.valid[k] & ~row.above_minus_tau[k]);
    previous_near = near;
    near = next_near;
  }
  totals = sum;
  if (any_floor == 0) return;
  // rank(u): the set bits before pixel u. Runs tile the row, so each run costs one rank.
  floor[words] = pole[words] = 0;
  std::uint32_t* floor_before = p.floor_before;
  std::uint32_t* pole_before = p.pole_before;
  floor_before[0] = pole_before[0] = 0;
  for (int k = 0; k < words; ++k) {
    floor_before[k + 1] = floor_before[k] + popcount(floor[k]);
    pole_before[k + 1] = pole_before[k] + popcount(pole[k]);
  }
  // Set bits before a run's end.
  auto rank = [](const std::uint64_t* bits, const std::uint32_t* before, const FloorRun& run)
                  __attribute__((always_inline)) { return before[run.end_word] + popcount(bits[run.end_word] & run.end_bits); };
  const FloorRun* run = p.floor_runs + p.floor_run_begin[v];
  const FloorRun* const end = p.floor_runs + p.floor_run_begin[v + 1];
  std::uint32_t* counts = p.counts;
  std::uint32_t floor_done = 0, pole_done = 0;
  if (any_pole == 0) {
    for (; run != end; ++run) {
      const std::uint32_t floor_now = rank(floor, floor_before, *run);
      counts[run->key + int(PixelClass::kFloor)] += floor_now - floor_done;
      floor_done = floor_now;
    }
    return;
  }
  for (; run != end; ++run) {
    const std::uint32_t floor_now = rank(floor, floor_before, *run);
    const std::uint32_t pole_now = rank(pole, pole_before, *run);
    counts[run->key + int(PixelClass::kFloor)] += floor_now - floor_done;
    counts[run->key + int(PixelClass::kPoleFloor)] += pole_now - pole_done;
    floor_done = floor_now;
    pole_done = pole_now;
  }
}

// Each pixel's PixelClass from its row's planes (for pictures and tests; not on the fast path).
inline void writeClasses(const FramePass& p, int v, const RowPlanes& row, std::uint8_t* out) {
  const std::uint64_t* mask = p.mask_bits + static_cast<std::size_t>(v) * p.words;
  for (int u = 0; u < p.width; ++u) {
    const int k = u >> 6;
    const std::uint64_t bit = std::uint64_t{1} << (u & 63);
    PixelClass c;
    if (!(row.valid[k] & bit)) c = (mask[k] & bit) ? PixelClass::kNoReadingMasked : PixelClass::kNoReading;
    else if (!(row.above_minus_tau[k] & bit)) c = PixelClass::kBelowFloor;
    else if (!(row.above_tau[k] & bit)) c = (p.pole_bits[k] & bit) ? PixelClass::kPoleFloor : PixelClass::kFloor;
    else if (!(row.above_tau_h[k] & bit)) c = PixelClass::kObstacle;
    else c = PixelClass::kPassUnder;
    out[u] = static_cast<std::uint8_t>(c);
  }
}

inline void runFramePass(const FramePass& p) {
  const int height = p.height;
  auto planes = [&](int v) __attribute__((always_inline)) { return p.planes[v % 3]; };
  RowTotals totals{};
  const bool one_sign = p.raw_sign[0] == p.raw_sign[1] && p.raw_sign[1] == p.raw_sign[2];
  for (int v = 0; v <= height; ++v) {
    if (v < height) {
      if (!p.raw) classifyRow<SampleKind::kMillimetres>(p, v, planes(v));
      else if (one_sign) classifyRow<SampleKind::kRawOneSign>(p, v, planes(v));
      else classifyRow<SampleKind::kRaw>(p, v, planes(v));
      markPoleSources(p, v > 0 ? planes(v - 1) : p.edge, planes(v));
    }
    if (v == 0) continue;
    const int done = v - 1;  // row done is final now that the row below it is classified
    finishRow(p, done, done > 0 ? planes(done - 1) : p.edge, planes(done), done + 1 < height ? planes(done + 1) : p.edge,
              totals);
    if (p.classes_out) writeClasses(p, done, planes(done), p.classes_out + static_cast<std::size_t>(done) * p.width);
  }
  std::uint32_t* outside = p.counts + static_cast<std::size_t>(p.outside_cell) * kSlots;
  outside[int(PixelClass::kNoReading)] += static_cast<std::uint32_t>(totals.no_reading);
  outside[int(PixelClass::kNoReadingMasked)] += static_cast<std::uint32_t>(totals.no_reading_masked);
  outside[int(PixelClass::kPassUnder)] += static_cast<std::uint32_t>(totals.pass_under);
  outside[int(PixelClass::kBelowFloor)] += static_cast<std::uint32_t>(totals.below_floor);
}
