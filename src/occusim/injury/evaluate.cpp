#include "occusim/injury/evaluate.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "occusim/injury/bric.hpp"
#include "occusim/injury/cfc_filter.hpp"
#include "occusim/injury/clip3ms.hpp"
#include "occusim/injury/hic.hpp"
#include "occusim/injury/limits.hpp"
#include "occusim/injury/nij.hpp"

namespace occusim::injury {

int TimeHistory::find(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  return -1;
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Reads (and filters) the columns of one criterion; `error` is set instead when the sample rate is
// too low for the class.
struct Context {
  const TimeHistory& h;
  bool filter;
  double rate() const { return 1.0 / h.dt; }
  bool rate_ok(double cfc) const { return !filter || rate() >= min_sample_rate(cfc) * (1.0 - 1e-9); }
  std::vector<double> column(const std::string& name, double cfc) const {
    const int c = h.find(name);
    if (c < 0) throw std::invalid_argument("no column \"" + name + "\" in the time history");
    const auto& x = h.columns[static_cast<std::size_t>(c)];
    return filter ? cfc_filter(x, cfc, rate()) : x;
  }
  Sampled sampled(const std::vector<double>& x) const { return {x, h.t0, h.dt}; }
};

std::string rate_error(const Context& ctx, double cfc) {
  return "CFC " + std::to_string(static_cast<int>(cfc)) + " needs a sample rate of at least " +
         std::to_string(static_cast<int>(min_sample_rate(cfc))) + " Hz; the data have " +
         std::to_string(static_cast<int>(std::lround(ctx.rate()))) + " Hz (raise output.rate)";
}

Criterion make(std::string name, std::string unit, std::optional<double> limit, std::string channel,
               std::string source, double cfc) {
  Criterion c;
  c.name = std::move(name);
  c.unit = std::move(unit);
  c.limit = limit;
  c.channel = std::move(channel);
  c.source = std::move(source);
  c.cfc = cfc;
  return c;
}

void finish(Criterion& c, double value) {
  c.value = value;
  if (c.limit) c.pass = value <= *c.limit;
}

// Resultant of three filtered components (J211-1: filter first, then form resultants), scaled.
std::vector<double> resultant(const Context& ctx, const std::array<std::string, 3>& names, double cfc, double scale) {
  std::vector<double> r;
  std::vector<double> comp[3];
  for (int k = 0; k < 3; ++k) comp[k] = ctx.column(names[static_cast<std::size_t>(k)], cfc);
  r.resize(comp[0].size());
  for (std::size_t i = 0; i < r.size(); ++i)
    r[i] = scale * std::sqrt(comp[0][i] * comp[0][i] + comp[1][i] * comp[1][i] + comp[2][i] * comp[2][i]);
  return r;
}

std::string describe3(const std::array<std::string, 3>& n) { return n[0] + ", " + n[1] + ", " + n[2]; }

void head(const Context& ctx, const ChannelMap& m, std::vector<Criterion>& out) {
  if (m.head_acc[0].empty()) return;
  const std::string ch = describe3(m.head_acc) + " (resultant)";
  Criterion h15 = make("HIC15", "", limits::kHic15, ch, "FMVSS 208 S6.2", limits::kCfcHead);
  Criterion h36 = make("HIC36", "", limits::kHic36, ch, "FMVSS 208 S6.2 (pre-2000 HIC36 limit)", limits::kCfcHead);
  if (!ctx.rate_ok(limits::kCfcHead)) {
    for (Criterion* c : {&h15, &h36}) c->value = kNaN, c->error = rate_error(ctx, limits::kCfcHead);
  } else {
    const auto a = resultant(ctx, m.head_acc, limits::kCfcHead, m.acc_to_g);
    const HicResult r15 = hic(ctx.sampled(a), 0.015), r36 = hic(ctx.sampled(a), 0.036);
    finish(h15, r15.value), h15.t_start = r15.t1, h15.t_end = r15.t2;
    finish(h36, r36.value), h36.t_start = r36.t1, h36.t_end = r36.t2;
  }
  out.push_back(h15);
  out.push_back(h36);
}

void chest(const Context& ctx, const ChannelMap& m, std::vector<Criterion>& out) {
  if (m.chest_acc[0].empty()) return;
  Criterion c = make("chest_3ms", "g", limits::kChest3ms, describe3(m.chest_acc) + " (resultant)",
                     "FMVSS 208 S6.3 (cumulative 3 ms)", limits::kCfcChest);
  if (!ctx.rate_ok(limits::kCfcChest)) {
    c.value = kNaN, c.error = rate_error(ctx, limits::kCfcChest);
  } else {
    const auto a = resultant(ctx, m.chest_acc, limits::kCfcChest, m.acc_to_g);
    const ClipResult r = clip_cumulative(ctx.sampled(a), 0.003);
    finish(c, r.value), c.t_start = r.t_first, c.t_end = r.t_last;
  }
  out.push_back(c);
}

void bric_criterion(const Context& ctx, const ChannelMap& m, std::vector<Criterion>& out) {
  if (m.head_angvel[0].empty()) return;
  Criterion c = make("BrIC", "", std::nullopt, describe3(m.head_angvel),
                     "Takhounts et al. 2013, Stapp Car Crash J. 57 (no FMVSS 208 limit)", limits::kCfcBric);
  if (!ctx.rate_ok(limits::kCfcBric)) {
    c.value = kNaN, c.error = rate_error(ctx, limits::kCfcBric);
  } else {
    std::vector<double> w[3];
    for (int k = 0; k < 3; ++k) w[k] = ctx.column(m.head_angvel[static_cast<std::size_t>(k)], limits::kCfcBric);
    finish(c, bric(ctx.sampled(w[0]), ctx.sampled(w[1]), ctx.sampled(w[2])).value);
  }
  out.push_back(c);
}

void neck(const Context& ctx, const ChannelMap& m, std::vector<Criterion>& out) {
  if (m.neck_fz.empty()) return;
  const double cfc = limits::kCfcNeck;
  const std::string ch = m.neck_fx + ", " + m.neck_fz + ", " + m.neck_my;
  const char* src = "FMVSS 208 S6.6";
  std::vector<Criterion> cs = {make("Nij", "", limits::kNij, ch, src, cfc)};
  for (const char* q : {"NTE", "NTF", "NCE", "NCF"})
    cs.push_back(make(std::string("Nij_") + q, "", limits::kNij, ch, src, cfc));
  cs.push_back(make("neck_tension", "N", limits::kNeckTension, m.neck_fz, src, cfc));
  cs.push_back(make("neck_compression", "N", limits::kNeckCompression, m.neck_fz, src, cfc));
  if (!ctx.rate_ok(cfc)) {
    for (Criterion& c : cs) c.value = kNaN, c.error = rate_error(ctx, cfc);
  } else {
    const auto fx = ctx.column(m.neck_fx, cfc), fz = ctx.column(m.neck_fz, cfc), my = ctx.column(m.neck_my, cfc);
    const NijResult r = nij(ctx.sampled(fx), ctx.sampled(fz), ctx.sampled(my), NijIntercepts{}, m.oc_offset);
    finish(cs[0], r.max), cs[0].t_start = r.time;
    for (int q = 0; q < 4; ++q) finish(cs[1 + q], r.quadrant_max[q]), cs[1 + q].t_start = r.quadrant_time[q];
    const Peak t = peak_max(ctx.sampled(fz)), c = peak_min(ctx.sampled(fz));  // tension > 0
    finish(cs[5], std::max(t.value, 0.0)), cs[5].t_start = t.time;
    finish(cs[6], std::max(-c.value, 0.0)), cs[6].t_start = c.time;
  }
  out.insert(out.end(), cs.begin(), cs.end());
}

// Peak axial compression of one femur (compression < 0 in the channel; the value is its magnitude).
void femur(const Context& ctx, const std::string& column, const char* name, std::vector<Criterion>& out) {
  if (column.empty()) return;
  Criterion c = make(name, "N", limits::kFemur, column, "FMVSS 208 S6.5 (axial compression)", limits::kCfcFemur);
  if (!ctx.rate_ok(limits::kCfcFemur)) {
    c.value = kNaN, c.error = rate_error(ctx, limits::kCfcFemur);
  } else {
    const auto f = ctx.column(column, limits::kCfcFemur);
    const Peak p = peak_min(ctx.sampled(f));
    finish(c, std::max(-p.value, 0.0)), c.t_start = p.time;
  }
  out.push_back(c);
}

std::vector<PeakValue> peaks(const Context& ctx, const ChannelMap& m) {
  std::vector<PeakValue> out;
  for (const auto& pc : m.peaks) {
    const double cfc = ctx.filter && ctx.rate_ok(pc.cfc) ? pc.cfc : 0.0;
    const auto x = cfc > 0.0 ? ctx.column(pc.name, cfc) : Context{ctx.h, false}.column(pc.name, 0.0);
    const Peak p = peak_abs(ctx.sampled(x));
    const int c = ctx.h.find(pc.name);
    const auto uc = static_cast<std::size_t>(c);
    out.push_back({pc.name, uc < ctx.h.units.size() ? ctx.h.units[uc] : "", p.value, p.time, cfc});
  }
  return out;
}

// The columns a criterion read, from its channel text ("a, b, c (resultant)").
std::vector<std::string> criterion_columns(const std::string& channel) {
  std::string text = channel;
  if (const auto p = text.find(" ("); p != std::string::npos) text.resize(p);
  std::vector<std::string> out;
  for (std::size_t start = 0;;) {
    const std::size_t comma = text.find(", ", start);
    out.push_back(text.substr(start, comma - start));
    if (comma == std::string::npos) return out;
    start = comma + 2;
  }
}

// Why a criterion came out infinite or NaN (JSON `value: null`; issue 18, item 14): the sample of
// largest magnitude among its columns, which overflowed the criterion (a unit or scale mistake).
std::string non_finite_reason(const TimeHistory& h, const Criterion& c) {
  std::string column;
  double peak = -1.0, at = 0.0;
  for (const auto& name : criterion_columns(c.channel)) {
    const int k = h.find(name);
    if (k < 0) continue;
    const auto& x = h.columns[static_cast<std::size_t>(k)];
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double v = std::isfinite(x[i]) ? std::abs(x[i]) : std::numeric_limits<double>::infinity();
      if (v > peak) peak = v, column = name, at = h.t0 + static_cast<double>(i) * h.dt;
    }
  }
  char buf[160];
  std::snprintf(buf, sizeof buf, " reaches %.6g at t = %.6g s", peak, at);
  return "not computed: the value is not finite" +
         (column.empty() ? std::string() : "; column " + column + buf) +
         ", too large for the criterion (check the channel's unit and scale)";
}

}  // namespace

Evaluation evaluate(const TimeHistory& h, const ChannelMap& m, bool filter) {
  if (!(h.dt > 0.0)) throw std::invalid_argument("the time history needs a positive sample interval");
  const Context ctx{h, filter};
  Evaluation e;
  e.filtered = filter;
  head(ctx, m, e.criteria);
  chest(ctx, m, e.criteria);
  neck(ctx, m, e.criteria);
  femur(ctx, m.femur_left, "femur_left", e.criteria);
  femur(ctx, m.femur_right, "femur_right", e.criteria);
  bric_criterion(ctx, m, e.criteria);
  e.peaks = peaks(ctx, m);
  for (Criterion& c : e.criteria)
    if (!std::isfinite(c.value) && c.error.empty()) c.error = non_finite_reason(h, c), c.pass.reset();
  return e;
}

}  // namespace occusim::injury
