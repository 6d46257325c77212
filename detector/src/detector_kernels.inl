// The detector's per-row passes, included once per instruction set by obstacle_detector.cpp inside a
// namespace that defines N (lanes), the vector types f32 and i32, widenU16, signBits and compressStore,
// and the lane masks: Mask, gtMask, geMask, leMask, maskAnd, and packBits (kGroupsPerPack groups' masks
// to bits). Everything here is plain per-lane arithmetic, so every copy computes the same numbers.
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

// Pass 1, row v: the row's bit planes, and its obstacle pixels counted in their cells.
//
// Raw 11-bit samples s are classified without computing depth: with 1/z = slope s + offset, a pixel
// is higher than theta above the floor when z (n . ray) + d > theta, i.e. (z > 0) when
// n . ray + (d - theta)(slope s + offset) > 0, which along a row is sign * s > a + b u: per row, a
// threshold linear in u for each of -tau, tau and tau_h (see prepareEncoding). Millimetre samples are
// classified by s (n . ray) against 1000 (theta - d). Valid depth is a range of samples.
enum class SampleKind { kMillimetres, kRaw, kRawOneSign };  // kRawOneSign: the three signs are equal

template <SampleKind kKind>
inline void classifyRow(const FramePass& p, int v, RowPlanes planes, RowTotals& totals) {
  constexpr bool kRaw = kKind != SampleKind::kMillimetres;
  const std::uint16_t* samples = p.samples + static_cast<std::size_t>(v) * p.width;
  // Everything the loop reads goes into locals first: the stores below may alias anything, and
  // would otherwise make the compiler reload each parameter for every group.
  const auto r = p.rows[v];
  const int width = p.width, words = p.words;
  using Term = FramePass::ColumnTerm;
  const float* height_du_u = p.column_terms[Term::kHeightDu];
  const float* forward_du_u = p.column_terms[Term::kForwardDu];
  const float* left_du_u = p.column_terms[Term::kLeftDu];
  constexpr int T = ObstacleDetector::kThresholds;
  const float* raw_b_u[T] = {p.column_terms[Term::kRawB0], p.column_terms[Term::kRawB1], p.column_terms[Term::kRawB2],
                             p.column_terms[Term::kRawB3]};
  const std::uint64_t* mask = p.mask_bits + static_cast<std::size_t>(v) * words;
  const f32 valid_min = splat(p.valid_min_sample), valid_max = splat(p.valid_max_sample);
  const f32 slope = splat(p.slope), inverse_offset = splat(p.inverse_offset), milli = splat(0.001f);
  const f32 forward0 = splat(r.forward0), left0 = splat(r.left0), height0 = splat(r.height0);
  const f32 x_min = splat(p.x_min), y_min = splat(p.y_min), num_x = splat(p.num_x), num_y = splat(p.num_y);
  const f32 num_y_cells = splat(p.num_y_cells);
  const i32 outside = splat(p.outside_cell);
  // Raw: sign * s > a + b u for each threshold. Millimetres: s (n . ray) > limit.
  f32 sign[T], a[T], limit[T];
  const f32 drop_ray_add = splat(p.drop_ray_add);
  for (int i = 0; i < T; ++i) {
    if constexpr (kRaw) {
      sign[i] = splat(p.raw_sign[i]);
      a[i] = splat(p.raw_rows[v].a[i]);
    } else {
      limit[i] = splat(p.millimetre_limit[i]);
    }
  }
  std::int32_t* obstacle_keys = p.obstacle_keys;
  int num_obstacles = 0;
  RowTotals sum = totals;  // in locals: the stores below might alias it

  // One pack of groups (kGroupsPerPack * N pixels from s_ptr) classified into bits, a class at a time
  // (which keeps few vectors live). Lanes past the width are cleared by the word's live bits.
  struct PackBits {
    std::uint64_t valid, above_minus_tau, above_tau, above_tau_h, above_drop;
  };
  // u: the pack's first pixel.
  auto classifyPack = [&](const std::uint16_t* s_ptr, int u) __attribute__((always_inline)) {
    constexpr int G = kGroupsPerPack;
    f32 sample[G];
    Mask m[G];
    for (int g = 0; g < G; ++g) sample[g] = __builtin_convertvector(widenU16(s_ptr + g * N), f32);
    PackBits bits;
    for (int g = 0; g < G; ++g) m[g] = maskAnd(geMask(sample[g], valid_min), leMask(sample[g], valid_max));
    bits.valid = packBits(m);
    if constexpr (kKind == SampleKind::kMillimetres) {
      // The drop threshold first, while the samples are depths: s (n . ray + k) >= 1000 (theta - d).
      for (int g = 0; g < G; ++g)
        m[g] = geMask(sample[g] * (height0 + drop_ray_add + load<f32>(height_du_u + u + g * N)), limit[3]);
      bits.above_drop = packBits(m);
      for (int g = 0; g < G; ++g) sample[g] = sample[g] * (height0 + load<f32>(height_du_u + u + g * N));  // 1000 (h - d)
      for (int g = 0; g < G; ++g) m[g] = geMask(sample[g], limit[0]);
      bits.above_minus_tau = packBits(m);
      for (int g = 0; g < G; ++g) m[g] = gtMask(sample[g], limit[1]);
      bits.above_tau = packBits(m);
      for (int g = 0; g < G; ++g) m[g] = gtMask(sample[g], limit[2]);
      bits.above_tau_h = packBits(m);
    } else {
      if constexpr (kKind == SampleKind::kRawOneSign)
        for (int g = 0; g < G; ++g) sample[g] = sign[0] * sample[g];
      // Raw: sign * s against a + b u.
      auto signed_sample = [&](int i, int g) __attribute__((always_inline)) {
        if constexpr (kKind == SampleKind::kRawOneSign) return sample[g];
        else return sign[i] * sample[g];
      };
      auto threshold = [&](int i, int g) __attribute__((always_inline)) { return a[i] + load<f32>(raw_b_u[i] + u + g * N); };
      for (int g = 0; g < G; ++g) m[g] = geMask(signed_sample(0, g), threshold(0, g));
      bits.above_minus_tau = packBits(m);
      for (int g = 0; g < G; ++g) m[g] = gtMask(signed_sample(1, g), threshold(1, g));
      bits.above_tau = packBits(m);
      for (int g = 0; g < G; ++g) m[g] = gtMask(signed_sample(2, g), threshold(2, g));
      bits.above_tau_h = packBits(m);
      for (int g = 0; g < G; ++g) m[g] = geMask(signed_sample(3, g), threshold(3, g));
      bits.above_drop = packBits(m);
    }
    return bits;
  };
  // One group's obstacle lanes, projected to their cells: keys appended in pixel order.
  auto project = [&](const std::uint16_t* s_ptr, int u, unsigned obstacle_lanes) __attribute__((always_inline)) {
    const f32 sample = __builtin_convertvector(widenU16(s_ptr), f32);
    f32 z;
    if constexpr (kRaw) {
      z = splat(1.0f) / (sample * slope + inverse_offset);  // lanes without depth are not obstacles
    } else {
      z = sample * milli;
    }
    // Grid coordinates in cells: the row coefficients already include 1 / cell size.
    const f32 x_cells = z * (forward0 + load<f32>(forward_du_u + u)) - x_min;
    const f32 y_cells = z * (left0 + load<f32>(left_du_u + u)) - y_min;
    const i32 in_grid = (x_cells >= 0.0f) & (x_cells < num_x) & (y_cells >= 0.0f) & (y_cells < num_y);
    // Lanes outside the grid are zeroed (all bits clear is 0.0f), so every conversion is in range.
    const f32 ix = __builtin_convertvector(__builtin_convertvector((f32)((i32)x_cells & in_grid), i32), f32);
    const i32 iy = __builtin_convertvector((f32)((i32)y_cells & in_grid), i32);
    const i32 projected = __builtin_convertvector(ix * num_y_cells, i32) + iy;
    const i32 key = select(in_grid, projected, outside) * kSlots + int(PixelClass::kObstacle);
    num_obstacles += compressStore(key, obstacle_lanes, obstacle_keys + num_obstacles);
  };

  // A word is 64 / N groups, classified kGroupsPerPack at a time into bits (see packBits).
  constexpr int kGroupsPerWord = 64 / N;
  static_assert(kGroupsPerWord % kGroupsPerPack == 0, "a word holds whole packs");
  std::uint16_t padded[64];  // the last word's samples when the width ends inside it
  for (int k = 0; k < words; ++k) {
    const std::uint16_t* word_samples = samples + 64 * k;
    if (64 * (k + 1) > width) {
      std::memset(padded, 0, sizeof padded);
      std::memcpy(padded, word_samples, static_cast<std::size_t>(width - 64 * k) * sizeof(std::uint16_t));
      word_samples = padded;
    }
    std::uint64_t valid = 0, above_minus_tau = 0, above_tau = 0, above_tau_h = 0, above_drop = 0;
    for (int pack = 0; pack < kGroupsPerWord / kGroupsPerPack; ++pack) {
      const int offset = pack * kGroupsPerPack * N;
      const PackBits bits = classifyPack(word_samples + offset, 64 * k + offset);
      valid |= bits.valid << offset;
      above_minus_tau |= bits.above_minus_tau << offset;
      above_tau |= bits.above_tau << offset;
      above_tau_h |= bits.above_tau_h << offset;
      above_drop |= bits.above_drop << offset;
    }
    valid &= p.live_bits[k];
    planes.valid[k] = valid;
    planes.above_minus_tau[k] = above_minus_tau & valid;
    planes.above_tau[k] = above_tau & valid;
    planes.above_tau_h[k] = above_tau_h & valid;
    planes.drop[k] = valid & ~above_drop;
    const std::uint64_t invalid = ~valid & p.live_bits[k];
    planes.unmasked_invalid[k] = invalid & ~mask[k];
    sum.no_reading += popcount(invalid & ~mask[k]);
    sum.no_reading_masked += popcount(invalid & mask[k]);
    sum.pass_under += popcount(above_tau_h & valid);
    sum.below_floor += popcount(valid & ~above_minus_tau & above_drop);  // not deep enough to be a drop
    // Obstacles are a minority of pixels, in few groups: those are projected one group at a time.
    std::uint64_t obstacles = valid & above_tau & ~above_tau_h;
    constexpr std::uint64_t kGroupLanes = (std::uint64_t{1} << N) - 1;
    while (obstacles != 0) {
      const int offset = __builtin_ctzll(obstacles) / N * N;
      project(word_samples + offset, 64 * k + offset, static_cast<unsigned>((obstacles >> offset) & kGroupLanes));
      obstacles &= ~(kGroupLanes << offset);
    }
  }
  totals = sum;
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
    std::uint64_t any = 0;
    for (int k = 0; k < words; ++k) any |= row.pole_source[k] = row.unmasked_invalid[k];
    *row.any_pole_source = any;
    return;
  }
  std::uint64_t* tall = row.pole_source;  // first the columns of 3, then the sources, in place
  std::uint64_t any_tall = 0;
  for (int k = 0; k < words; ++k) {
    row.invalid_two_rows[k] = row.unmasked_invalid[k] & above.unmasked_invalid[k];
    any_tall |= tall[k] = row.unmasked_invalid[k] & above.invalid_two_rows[k];
  }
  *row.any_pole_source = any_tall;  // no column of 3 (all tall words clear): no source
  if (any_tall == 0) return;
  // Bit u of word k is pixel 64 k + u. start: pixels u with u, u + 1 and u + 2 tall (bits from the
  // next word shift in at the top); a source is any pixel of such a run (bits from the previous
  // word's starts shift in at the bottom). Planes have a zero word before and after, so both loops
  // are plain element-wise ones (which the compiler vectorises).
  std::uint64_t* __restrict start = p.start_bits;
  for (int k = 0; k < words; ++k) {
    const std::uint64_t t = tall[k], next = tall[k + 1];
    start[k] = t & ((t >> 1) | (next << 63)) & ((t >> 2) | (next << 62));
  }
  std::uint64_t any_source = 0;
  for (int k = 0; k < words; ++k) {
    const std::uint64_t source = start[k] | (start[k] << 1) | (start[k - 1] >> 63) | (start[k] << 2) | (start[k - 1] >> 62);
    tall[k] = source;
    any_source |= source;
  }
  *row.any_pole_source = any_source;
}

// Pass 2, row v (once rows v - 1 and v + 1 have their pole sources): floor pixels with a pole source
// among their 8 neighbours become pole pixels; then the floor and pole pixels are counted in
// the row's floor-cell runs.
inline void finishRow(const FramePass& p, int v, const RowPlanes& above, const RowPlanes& row, const RowPlanes& below) {
  const int words = p.words;
  std::uint64_t* floor = p.floor_bits;
  std::uint64_t* pole = p.pole_bits;
  std::uint64_t any_floor = 0, any_pole = 0;
  if ((*above.any_pole_source | *row.any_pole_source | *below.any_pole_source) == 0 || !p.infinite_poles) {
    for (int k = 0; k < words; ++k) {  // no source nearby: every floor-like pixel is floor
      any_floor |= floor[k] = row.above_minus_tau[k] & ~row.above_tau[k];
      pole[k] = 0;
    }
  } else {
    // The three rows' sources OR-ed (planes have a zero word before and after).
    auto near = [&](int k) __attribute__((always_inline)) {
      return above.pole_source[k] | row.pole_source[k] | below.pole_source[k];
    };
    for (int k = 0; k < words; ++k) {
      // The 8-neighbourhood: the three rows' source columns, spread one pixel left and right.
      const std::uint64_t spread = near(k) | (near(k) << 1) | (near(k - 1) >> 63) | (near(k) >> 1) | (near(k + 1) << 63);
      const std::uint64_t floor_like = row.above_minus_tau[k] & ~row.above_tau[k];
      const std::uint64_t poles = floor_like & spread;
      floor[k] = floor_like;  // poles included: see below
      pole[k] = poles;
      any_floor |= floor_like;
      any_pole |= poles;
    }
  }
  // Drop points go where their rays cross the floor too: into the opening they look through; and so
  // do points below the floor but not so deep (kBelowFloor: a lower floor, or a drop seen from
  // afar) and unmasked pixels of no reading (kNoReading: missing floor), in the cell's counts of
  // those classes (the frame's totals of both are the outside cell's).
  std::uint64_t any_drop = 0, any_missing = 0, any_below = 0;
  std::uint64_t* below_floor = p.below_floor_bits;
  for (int k = 0; k < words; ++k) {
    any_drop |= row.drop[k];
    any_missing |= row.unmasked_invalid[k];
    any_below |= below_floor[k] = row.valid[k] & ~row.above_minus_tau[k] & ~row.drop[k];
  }
  if (any_floor == 0 && any_drop == 0 && any_missing == 0 && any_below == 0) return;
  const std::uint64_t* run_starts = p.floor_run_starts + static_cast<std::size_t>(v) * words;
  const std::int32_t* run_of_word = p.floor_run_of_word + static_cast<std::size_t>(v) * words;
  const std::int32_t* keys = p.floor_run_keys;
  std::uint32_t* counts = p.counts;
  // Every pixel of a plane is counted as `c` in its run, word by word: a word's pixels are cut at
  // the starts of runs within it.
  auto countInRuns = [&](const std::uint64_t* bits, PixelClass c) __attribute__((always_inline)) {
    for (int k = 0; k < words; ++k) {
      std::uint64_t rest = bits[k];
      if (rest == 0) continue;
      int run = run_of_word[k];
      for (std::uint64_t starts = run_starts[k] & ~std::uint64_t{1}; starts != 0 && rest != 0; starts &= starts - 1, ++run) {
        const std::uint64_t before = (starts & -starts) - 1;  // the pixels before the next run's start
        counts[keys[run] + int(c)] += popcount(rest & before);
        rest &= ~before;
      }
      counts[keys[run] + int(c)] += popcount(rest);
    }
  };
  if (any_drop != 0) countInRuns(row.drop, PixelClass::kDrop);
  if (any_missing != 0) countInRuns(row.unmasked_invalid, PixelClass::kNoReading);
  if (any_below != 0) countInRuns(below_floor, PixelClass::kBelowFloor);
  if (any_floor == 0) return;
  // Every floor-like pixel is counted as floor; the few poles are then moved one by one.
  countInRuns(floor, PixelClass::kFloor);
  if (any_pole == 0) return;
  for (int k = 0; k < words; ++k) {
    for (std::uint64_t bits = pole[k]; bits != 0; bits &= bits - 1) {
      const int bit = __builtin_ctzll(bits);
      // The run holding pixel 64 k + bit: the word's first, and one more for each start after pixel 0
      // up to this one.
      const std::uint64_t up_to_bit = bit == 63 ? ~std::uint64_t{0} : (std::uint64_t{2} << bit) - 1;
      const int run = run_of_word[k] + popcount(run_starts[k] & ~std::uint64_t{1} & up_to_bit);
      --counts[keys[run] + int(PixelClass::kFloor)];
      ++counts[keys[run] + int(PixelClass::kPoleFloor)];
    }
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
    else if (row.drop[k] & bit) c = PixelClass::kDrop;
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
  const bool one_sign = p.raw_sign[0] == p.raw_sign[1] && p.raw_sign[1] == p.raw_sign[2] && p.raw_sign[2] == p.raw_sign[3];
  for (int v = 0; v <= height; ++v) {
    if (v < height) {
      if (!p.raw) classifyRow<SampleKind::kMillimetres>(p, v, planes(v), totals);
      else if (one_sign) classifyRow<SampleKind::kRawOneSign>(p, v, planes(v), totals);
      else classifyRow<SampleKind::kRaw>(p, v, planes(v), totals);
      markPoleSources(p, v > 0 ? planes(v - 1) : p.edge, planes(v));
    }
    if (v == 0) continue;
    const int done = v - 1;  // row done is final now that the row below it is classified
    finishRow(p, done, done > 0 ? planes(done - 1) : p.edge, planes(done), done + 1 < height ? planes(done + 1) : p.edge);
    if (p.classes_out) writeClasses(p, done, planes(done), p.classes_out + static_cast<std::size_t>(done) * p.width);
  }
  std::uint32_t* outside = p.counts + static_cast<std::size_t>(p.outside_cell) * kSlots;
  // Every unmasked pixel of no reading and every point below the floor, wherever its ray crosses the
  // floor (the runs put some here too).
  outside[int(PixelClass::kNoReading)] = static_cast<std::uint32_t>(totals.no_reading);
  outside[int(PixelClass::kNoReadingMasked)] += static_cast<std::uint32_t>(totals.no_reading_masked);
  outside[int(PixelClass::kPassUnder)] += static_cast<std::uint32_t>(totals.pass_under);
  outside[int(PixelClass::kBelowFloor)] = static_cast<std::uint32_t>(totals.below_floor);
}
