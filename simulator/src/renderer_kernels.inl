// The renderer's per-row work, written once for N lanes and compiled once per vector path
// (depth_renderer.cpp includes it in namespaces baseline, avx2 and avx512, each defining N, Floats,
// Ints, laneIndex() and sqrt()). Every operation is an IEEE single-precision one done lane by lane,
// and nothing is fused, so every path renders the same bits.

inline Floats splat(float x) { return Floats{} + x; }
inline Ints splat(std::int32_t x) { return Ints{} + x; }
template <typename V>
inline V load(const void* p) {
  V v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
template <typename V>
inline void store(void* p, V v) {
  std::memcpy(p, &v, sizeof v);
}
inline Floats pick(Ints mask, Floats a, Floats b) { return (Floats)(mask ? (Ints)a : (Ints)b); }
inline Ints pick(Ints mask, Ints a, Ints b) { return mask ? a : b; }
inline Floats min(Floats a, Floats b) { return pick(a < b, a, b); }
inline Floats max(Floats a, Floats b) { return pick(a > b, a, b); }
inline Floats abs(Floats a) { return (Floats)((Ints)a & 0x7fffffff); }
inline Floats columns(int u) { return __builtin_convertvector(laneIndex(), Floats) + static_cast<float>(u); }
// Lanes of the group at u that lie in [u0, u1].
inline Ints within(int u, int u0, int u1) {
  const Ints lane = laneIndex() + u;
  return (lane >= u0) & (lane <= u1);
}

// 1/d, with d kept at least 1e-20 from 0 (its sign kept) so that slab tests never see 0 * inf.
inline Floats safeInverse(Floats d) {
  const Floats tiny = (Floats)(((Ints)d & int(0x80000000u)) | (Ints)splat(1e-20f));
  return splat(1.0f) / pick(abs(d) < 1e-20f, tiny, d);
}

void startRow(RowBuffers& row, int width, const Eigen::Vector3f& start, const Eigen::Vector3f& step, float camera_height) {
  const Floats x0 = splat(start.x()), y0 = splat(start.y()), z0 = splat(start.z());
  const Floats sx = splat(step.x()), sy = splat(step.y()), sz = splat(step.z());
  for (int u = 0; u < width; u += N) {
    const Floats fu = columns(u);
    const Floats dx = x0 + sx * fu, dy = y0 + sy * fu, dz = z0 + sz * fu;
    store(&row.dx[u], dx);
    store(&row.dy[u], dy);
    store(&row.dz[u], dz);
    store(&row.inv_x[u], safeInverse(dx));
    store(&row.inv_y[u], safeInverse(dy));
    const Floats iz = safeInverse(dz);
    store(&row.inv_z[u], iz);
    const Floats inverse_norm = splat(1.0f) / sqrt(dx * dx + dy * dy + dz * dz);
    store(&row.inv_norm[u], inverse_norm);
    const Ints floor = dz < 0.0f;
    store(&row.depth[u], pick(floor, -camera_height * iz, splat(kInfinity)));
    store(&row.cosine[u], abs(dz) * inverse_norm);
    store(&row.id[u], pick(floor, splat(kFloor), splat(kNothing)));
  }
}

// Keeps, in each pixel of [u0, u1], the nearer of what it saw and `t` where `hit`.
inline void keepNearer(RowBuffers& row, int u, Ints hit, Floats t, Floats cosine, std::int32_t id) {
  const Floats depth = load<Floats>(&row.depth[u]);
  hit &= t < depth;
  store(&row.depth[u], pick(hit, t, depth));
  store(&row.cosine[u], pick(hit, cosine, load<Floats>(&row.cosine[u])));
  store(&row.id[u], pick(hit, splat(id), load<Ints>(&row.id[u])));
}

void hitBox(RowBuffers& row, int u0, int u1, const Eigen::Vector3f& o, const Box& box, std::int32_t id) {
  const Floats lo_x = splat(float(box.min_corner.x()) - o.x()), hi_x = splat(float(box.max_corner.x()) - o.x());
  const Floats lo_y = splat(float(box.min_corner.y()) - o.y()), hi_y = splat(float(box.max_corner.y()) - o.y());
  const Floats lo_z = splat(float(box.min_corner.z()) - o.z()), hi_z = splat(float(box.max_corner.z()) - o.z());
  for (int u = u0 / N * N; u <= u1; u += N) {
    const Floats ix = load<Floats>(&row.inv_x[u]), iy = load<Floats>(&row.inv_y[u]), iz = load<Floats>(&row.inv_z[u]);
    const Floats ax = lo_x * ix, bx = hi_x * ix, ay = lo_y * iy, by = hi_y * iy, az = lo_z * iz, bz = hi_z * iz;
    const Floats near_x = min(ax, bx), near_y = min(ay, by), near_z = min(az, bz);
    const Floats t_near = max(max(near_x, near_y), near_z);
    const Floats t_far = min(min(max(ax, bx), max(ay, by)), max(az, bz));
    const Ints hit = within(u, u0, u1) & (t_near <= t_far) & (t_near > 0.0f);
    // The face entered is the slab that was entered last.
    const Floats along = pick(t_near == near_x, load<Floats>(&row.dx[u]),
                              pick(t_near == near_y, load<Floats>(&row.dy[u]), load<Floats>(&row.dz[u])));
    keepNearer(row, u, hit, t_near, abs(along) * load<Floats>(&row.inv_norm[u]), id);
  }
}

void hitCylinder(RowBuffers& row, int u0, int u1, const Eigen::Vector3f& o, const Cylinder& c, float radius,
                 std::int32_t id) {
  const float ox_s = o.x() - float(c.centre.x()), oy_s = o.y() - float(c.centre.y());
  const float cc_s = ox_s * ox_s + oy_s * oy_s - radius * radius;
  const float z_lo_s = float(c.z_min) - o.z(), z_hi_s = float(c.z_max) - o.z();
  const Floats ox = splat(ox_s), oy = splat(oy_s), cc = splat(cc_s), z_lo = splat(z_lo_s), z_hi = splat(z_hi_s);
  const Floats inverse_radius = splat(1.0f / radius), radius_squared = splat(radius * radius);
  // The top seen from above, or the bottom from below; outside, the sides only.
  const bool has_cap = z_hi_s < 0.0f || z_lo_s > 0.0f;
  const Floats cap_z = splat(z_hi_s < 0.0f ? z_hi_s : z_lo_s);
  const bool outside = cc_s > 0.0f;
  for (int u = u0 / N * N; u <= u1; u += N) {
    const Floats dx = load<Floats>(&row.dx[u]), dy = load<Floats>(&row.dy[u]), dz = load<Floats>(&row.dz[u]);
    const Floats a = dx * dx + dy * dy;
    const Floats b = dx * ox + dy * oy;
    const Floats disc = b * b - a * cc;
    const Floats t_side = (-b - sqrt(max(disc, splat(0.0f)))) / max(a, splat(1e-20f));
    const Floats z_side = t_side * dz;
    Ints side = (disc >= 0.0f) & (t_side > 0.0f) & (z_side >= z_lo) & (z_side <= z_hi);
    if (!outside) side = Ints{};
    const Floats t_cap = cap_z * load<Floats>(&row.inv_z[u]);
    const Floats cx = ox + t_cap * dx, cy = oy + t_cap * dy;
    Ints cap = (t_cap > 0.0f) & (cx * cx + cy * cy <= radius_squared);
    if (!has_cap) cap = Ints{};
    const Floats inv_norm = load<Floats>(&row.inv_norm[u]);
    const Floats nx = ox + t_side * dx, ny = oy + t_side * dy;
    const Floats cosine = pick(side, abs(nx * dx + ny * dy) * inv_norm * inverse_radius, abs(dz) * inv_norm);
    keepNearer(row, u, within(u, u0, u1) & (side | cap), pick(side, t_side, t_cap), cosine, id);
  }
}

// A ray that reached the floor inside the opening's rim (or, for a step, the bottom of the opening
// above it) goes on down to the opening's far wall, its bottom or its ramp, whichever comes first.
void hitOpening(RowBuffers& row, int u0, int u1, const Eigen::Vector3f& o, const FloorOpening& h, std::int32_t id,
                std::int32_t first_opening_id) {
  // Everything relative to the camera.
  const float top = float(h.top_m) - o.z(), bottom = float(h.bottom_m) - o.z();
  const float lo_x_s = float(h.min_corner.x()) - o.x(), hi_x_s = float(h.max_corner.x()) - o.x();
  const float lo_y_s = float(h.min_corner.y()) - o.y(), hi_y_s = float(h.max_corner.y()) - o.y();
  // The ramp's surface: z = top - slope (ax x + ay y + b), ax x + ay y + b being how far in from its side.
  float ax = 0.0f, ay = 0.0f, b = 0.0f;
  switch (h.ramp_side) {
    case FloorOpening::Side::kMinX: ax = 1.0f, b = -lo_x_s; break;
    case FloorOpening::Side::kMaxX: ax = -1.0f, b = hi_x_s; break;
    case FloorOpening::Side::kMinY: ay = 1.0f, b = -lo_y_s; break;
    case FloorOpening::Side::kMaxY: ay = -1.0f, b = hi_y_s; break;
  }
  const float slope = float(h.ramp_slope);
  const bool has_ramp = slope > 0.0f;
  const Floats ramp_rise = splat(top - slope * b), slope_x = splat(slope * ax), slope_y = splat(slope * ay);
  const Floats ramp_inverse_norm = splat(1.0f / std::sqrt(1.0f + slope * slope));
  const Floats lo_x = splat(lo_x_s), hi_x = splat(hi_x_s), lo_y = splat(lo_y_s), hi_y = splat(hi_y_s);
  for (int u = u0 / N * N; u <= u1; u += N) {
    const Floats dx = load<Floats>(&row.dx[u]), dy = load<Floats>(&row.dy[u]), dz = load<Floats>(&row.dz[u]);
    const Floats t = load<Floats>(&row.depth[u]);
    const Ints seen = load<Ints>(&row.id[u]);
    const Floats x = t * dx, y = t * dy;
    const Ints enters = within(u, u0, u1) & ((seen == kFloor) | (seen >= first_opening_id)) & (dz < 0.0f) &
                        (abs(t * dz - top) <= 1e-3f) & (x >= lo_x) & (x <= hi_x) & (y >= lo_y) & (y <= hi_y);
    const Floats ix = load<Floats>(&row.inv_x[u]), iy = load<Floats>(&row.inv_y[u]);
    const Floats t_x = max(lo_x * ix, hi_x * ix), t_y = max(lo_y * iy, hi_y * iy);
    const Floats t_bottom = splat(bottom) * load<Floats>(&row.inv_z[u]);
    const Floats ramp_down = dz + slope_x * dx + slope_y * dy;  // < 0: the ray goes down toward the ramp
    Floats t_ramp = splat(kInfinity);
    if (has_ramp) t_ramp = pick(ramp_down < 0.0f, ramp_rise / pick(ramp_down < 0.0f, ramp_down, splat(-1.0f)), splat(kInfinity));
    const Floats t_exit = max(t, min(min(t_x, t_y), min(t_bottom, t_ramp)));
    const Floats along = pick(t_exit == t_x, dx, pick(t_exit == t_y, dy, pick(t_exit == t_bottom, dz, ramp_down * ramp_inverse_norm)));
    const Floats cosine = abs(along) * load<Floats>(&row.inv_norm[u]);
    store(&row.depth[u], pick(enters, t_exit, t));
    store(&row.cosine[u], pick(enters, cosine, load<Floats>(&row.cosine[u])));
    store(&row.id[u], pick(enters, splat(id), seen));
  }
}

// As std::clamp((d - offset) / slope + sigma g, 0, top) rounded, or no reading where d is 0.
void encodeRawRow(const FrameJob& job, const float* inverse_depth, const float* gaussian, std::uint16_t* out) {
  const Floats offset = splat(job.raw_offset), inverse_slope = splat(job.raw_inverse_slope);
  const Floats sigma = splat(job.raw_sigma), top = splat(job.raw_top);
  for (int u = 0; u < job.width; u += N) {  // rows are padded to whole groups
    const Floats d = load<Floats>(&inverse_depth[u]);
    const Floats x = (d - offset) * inverse_slope + sigma * load<Floats>(&gaussian[u]);
    const Floats raw = pick(x < 0.0f, splat(0.0f), pick(top < x, top, x));
    const Ints sample = pick(d > 0.0f, __builtin_convertvector(raw + 0.5f, Ints), splat(std::int32_t{DepthEncoding::kRawNoReading}));
    store(&out[u], __builtin_convertvector(sample, Shorts));
  }
}

// Rows [v0, v1) of a frame, with buffers of their own; each row draws from its own stream (seed,
// frame, row), so the frame is the same however the rows are shared among threads.
void renderRange(const FrameJob& job, int v0, int v1) {
  const int width = job.width;
  RowBuffers row(width);
  const std::size_t padded = row.depth.size();
  std::vector<std::int32_t> shadowed(padded), bits(padded), threshold(padded);
  std::vector<float> inverse_depth(padded), gaussian(padded);
  std::vector<std::uint16_t> encoded(job.raw_out != nullptr ? padded : 0);
  for (int v = v0; v < v1; ++v) {
    startRow(row, width, job.row_start[v], job.step, job.origin.z());
    for (std::size_t i = 0; i < job.num_placed; ++i) {
      const Placed& p = job.placed[i];
      if (v < p.bounds.v0 || v > p.bounds.v1) continue;
      if (p.index < job.num_boxes)
        hitBox(row, p.bounds.u0, p.bounds.u1, job.origin, job.scene->boxes[p.index], static_cast<std::int32_t>(1 + p.index));
      else
        hitCylinder(row, p.bounds.u0, p.bounds.u1, job.origin, job.scene->cylinders[p.index - job.num_boxes], p.radius,
                    static_cast<std::int32_t>(1 + p.index));
    }
    // Openings after everything above the floor (which a ray meets before the floor, if at all), each
    // after the one it is a step of.
    for (std::size_t i = 0; i < job.num_openings; ++i) {
      const Placed& p = job.openings[i];
      if (v < p.bounds.v0 || v > p.bounds.v1) continue;
      hitOpening(row, p.bounds.u0, p.bounds.u1, job.origin, job.scene->openings[p.index],
                 job.first_opening_id + p.index, job.first_opening_id);
    }
    for (std::size_t u = 0; u < padded; u += N)  // 1 / inf = 0 where nothing was hit
      store(&inverse_depth[u], splat(1.0f) / load<Floats>(&row.depth[u]));
    // The projector's shadow: a point lights up only if no nearer surface lies on the projector's ray
    // to it. Along a row (an epipolar line) the projector sees column u - f b / z; walking away from
    // the projector's side, a point whose projector column is not beyond every one seen so far is
    // hidden from it.
    std::fill(shadowed.begin(), shadowed.end(), 0);
    if (job.shadow_shift > 0.0f) {
      float seen = kInfinity;
      for (int u = width - 1; u >= 0; --u) {
        if (row.id[u] == kNothing) continue;
        const float projector_u = u - job.shadow_shift * inverse_depth[u];
        if (projector_u >= seen) shadowed[u] = -1;
        else seen = projector_u;
      }
    } else if (job.shadow_shift < 0.0f) {
      float seen = -kInfinity;
      for (int u = 0; u < width; ++u) {
        if (row.id[u] == kNothing) continue;
        const float projector_u = u - job.shadow_shift * inverse_depth[u];
        if (projector_u <= seen) shadowed[u] = -1;
        else seen = projector_u;
      }
    }
    // One 64-bit draw for two pixels: for each, 12 bits pick a normal quantile, 20 a uniform. Draw i
    // of the row's stream is splitmix64's output at state + (i + 1) gamma, so they are independent.
    const std::uint64_t stream = rowStream(job.seed, job.seq, v);
    for (int i = 0; i < (width + 1) / 2; ++i) {  // an odd row's last draw lands in the padding
      const std::uint64_t draw = splitmix64(stream + static_cast<std::uint64_t>(i + 1) * kSplitmixGamma);
      bits[2 * i] = static_cast<std::int32_t>(static_cast<std::uint32_t>(draw));
      bits[2 * i + 1] = static_cast<std::int32_t>(static_cast<std::uint32_t>(draw >> 32));
    }
    for (int u = 0; u < width; ++u) {
      gaussian[u] = job.gaussian_table[static_cast<std::uint32_t>(bits[u]) >> (32 - kGaussianTableBits)];
      threshold[u] = job.drop_threshold[row.id[u] + 1];
    }
    for (int u = 0; u < width; u += N) {
      const Floats z = load<Floats>(&row.depth[u]);
      const Ints returned = (load<Ints>(&shadowed[u]) == 0) & (z >= job.min_range) & (z <= job.max_range) &
                            (load<Floats>(&row.cosine[u]) >= job.grazing) &
                            ((load<Ints>(&bits[u]) & 0xFFFFF) >= load<Ints>(&threshold[u]));
      store(&inverse_depth[u], pick(returned, load<Floats>(&inverse_depth[u]), splat(0.0f)));
    }
    if (job.raw_out != nullptr) {
      encodeRawRow(job, inverse_depth.data(), gaussian.data(), encoded.data());
      std::memcpy(job.raw_out + static_cast<std::size_t>(v) * width, encoded.data(), sizeof(std::uint16_t) * width);
    } else {
      job.sink(job.sink_context, v, inverse_depth.data(), gaussian.data());
    }
  }
}
