#include "engine/run/metrics.h"

#include <cmath>
#include <complex>
#include <limits>
#include <numbers>

#include <Eigen/Dense>
#include <unsupported/Eigen/FFT>

#include "engine/core/did_you_mean.h"
#include "engine/core/error.h"
#include "engine/expr/compile.h"

namespace skidflow {

struct Metrics::Item {
  MetricSpec spec;
  Unit unit;
  Dimension dimension;  // of the result
  bool is_time = false;  // the signal is the time "t"
  bool accumulates = true;  // updated every step (not an expr or a dominant frequency)
  // A final value without a while condition: evaluated once, at the end, not every step.
  bool final_only = false;
  ExpressionProgram value;  // the signal, or an expression of signals
  int column = -1;      // column in the recording, for dominant_frequency
  bool has_when = false;
  ExpressionProgram when;
  ExpressionProgram expr_program;  // for take == expr, over earlier metrics
  // equivalent_fraction: the other deceleration and the speed, the target metric's index, and
  // the samples of speed, deceleration available ("signal") and other deceleration
  ExpressionProgram other, speed;
  bool is_fraction = false;  // take == "equivalent_fraction", not compared as text every step
  std::size_t target = 0;
  std::vector<double> speeds, available, others;
  // report_if, over earlier metrics and this one
  bool has_report = false;
  ExpressionProgram report_program;
  // accumulators
  bool started = false, active_before = false, below = true;
  double initial = 0, last = 0, max = -std::numeric_limits<double>::infinity();
  double min = std::numeric_limits<double>::infinity(), integral = 0, active_time = 0;
  double last_t = 0, last_y = 0, first_cross = 0, last_cross = 0;
  // first_time, last_time: the upward crossings of level, located inside their steps
  double first_located = std::numeric_limits<double>::quiet_NaN(), last_located = first_located;
  long crossings = 0;
};

Metrics::~Metrics() = default;

namespace {
// Which named band a dominant frequency lies in, or that it lies on its search's floor.
std::string FrequencyNote(const MetricSpec& spec, double f, double floor) {
  if (f <= floor * (1 + 1e-6))
    return "at the search's lower limit, " + FormatNumber(floor, 4) + " Hz: the strongest content may lie below it";
  for (const FrequencyBand& b : spec.bands)
    if (f >= b.from && f <= b.to) return "the " + b.name + " (" + FormatNumber(b.from, 4) + "-" + FormatNumber(b.to, 4) + " Hz)";
  return spec.bands.empty() ? "" : "in none of the named bands";
}

// A metric's expression through the one compile path (engine/expr/compile.h), of any
// dimension; a syntax or dimension error is thrown, for the constructor to name the metric
// and pass over it. Unknown names are the caller's to word.
CompiledExpression Compile(const std::string& text, const Expression::Resolver& resolve) {
  CompileRules rules;
  rules.resolve = resolve;
  CompiledExpression c = CompileExpression(text, rules);
  if (!c.problem.empty()) throw std::invalid_argument(c.problem);
  return c;
}
}  // namespace

// Equivalent fraction (see metrics.h): `other` and `speed` as signals, `other` of the
// signal's dimension, and `target` an earlier metric whose dimension is speed^2/deceleration.
void Metrics::CompileFraction(Item& item, const Dimension& signal_dimension, const Model& model, Diagnostics& d) const {
  const MetricSpec& s = item.spec;
  auto resolver = [&](const std::string& name) { return model.BindSignal(name); };
  auto compile = [&](const std::string& text, const std::string& role, Dimension& dimension) -> std::optional<ExpressionProgram> {
    CompiledExpression c = Compile(text, resolver);
    for (const std::string& n : c.unknown)
      d.Add(s.where, "metric " + s.id + ": its " + role + " names '" + n + "', no signal" + model.SignalHint(n));
    if (!c.ok()) return std::nullopt;
    dimension = c.dimension.dimension;
    return std::move(c.program);
  };
  Dimension other_dimension, speed_dimension;
  if (auto p = compile(s.other, "\"other\"", other_dimension)) item.other = std::move(*p);
  if (auto p = compile(s.speed, "\"speed\"", speed_dimension)) item.speed = std::move(*p);
  if (other_dimension != signal_dimension)
    d.Add(s.where, "metric " + s.id + ": \"other\" is " + other_dimension.ToString() + " but the signal is " +
                       signal_dimension.ToString() + " (both decelerations)");
  bool found = false;
  for (std::size_t k = 0; k < items_.size(); ++k)
    if (items_[k]->spec.id == s.target) {
      found = true;
      item.target = k;
      const Dimension expected = speed_dimension * speed_dimension / signal_dimension;
      if (items_[k]->dimension != expected)
        d.Add(s.where, "metric " + s.id + ": its target " + s.target + " is " + items_[k]->dimension.ToString() +
                           ", not speed^2/deceleration " + expected.ToString());
    }
  if (!found) d.Add(s.where, "metric " + s.id + ": its target '" + s.target + "' is no metric defined before it");
}

// report_if: an expression of the metrics before this one and of this one.
void Metrics::CompileReport(Item& item, Diagnostics& d) const {
  CompiledExpression c = Compile(item.spec.report_if, [&](const std::string& name) -> std::optional<Expression::Binding> {
    for (std::size_t k = 0; k < items_.size(); ++k)
      if (items_[k]->spec.id == name) return Expression::Binding{true, 0.0, static_cast<int>(k), items_[k]->dimension};
    if (name == item.spec.id) return Expression::Binding{true, 0.0, static_cast<int>(items_.size()), item.dimension};
    return std::nullopt;
  });
  for (const std::string& n : c.unknown)
    d.Add(item.spec.where, "metric " + item.spec.id + ": report_if names '" + n + "', no metric defined before it or itself");
  if (!c.ok()) return;
  item.report_program = std::move(c.program);
  item.has_report = true;
}

Metrics::Metrics(const Model& model, const std::vector<MetricSpec>& specs, const std::vector<std::string>& recorded) {
  Diagnostics d;
  std::vector<Dimension> earlier;
  for (const MetricSpec& s : specs) {
    auto item = std::make_unique<Item>();
    item->spec = s;
    item->accumulates = s.take != "expr" && s.take != "dominant_frequency";
    item->final_only = s.take == "final" && s.when.empty();
    try {
      item->unit = ParseUnit(s.unit_text);
    } catch (const std::invalid_argument& e) {
      d.Add(s.where, e.what());
      continue;
    }
    Dimension signal_dimension = Dimension::Time();
    auto signal_resolver = [&](const std::string& name) { return model.BindSignal(name); };
    try {
      if (s.take != "expr") {
        item->is_time = s.signal == "t";
        if (!item->is_time) {
          CompiledExpression c = Compile(s.signal, signal_resolver);
          for (const std::string& n : c.unknown) d.Add(s.where, "metric " + s.id + ": no signal '" + n + "'" + model.SignalHint(n));
          if (!c.ok()) continue;
          signal_dimension = c.dimension.dimension;
          item->value = std::move(c.program);
        }
      }
      if (!s.when.empty()) {
        CompiledExpression c = Compile(s.when, signal_resolver);
        for (const std::string& n : c.unknown)
          d.Add(s.where, "metric " + s.id + ": the while condition names '" + n + "', no signal" + model.SignalHint(n));
        if (c.ok()) {
          item->when = std::move(c.program);
          item->has_when = true;
        }
      }
      if (s.take == "integral") item->dimension = signal_dimension * Dimension::Time();
      else if (s.take == "rising_count") item->dimension = Dimension();
      else if (s.take == "first_time" || s.take == "last_time") item->dimension = Dimension::Time();
      else if (s.take == "rising_rate" || s.take == "dominant_frequency") item->dimension = Dimension() / Dimension::Time();
      else if (s.take == "expr") {
        CompiledExpression c = Compile(s.expr, [&](const std::string& name) -> std::optional<Expression::Binding> {
          for (std::size_t k = 0; k < items_.size(); ++k)
            if (items_[k]->spec.id == name) return Expression::Binding{true, 0.0, static_cast<int>(k), items_[k]->dimension};
          return std::nullopt;
        });
        std::vector<std::string> defined;
        for (const auto& other : items_) defined.push_back(other->spec.id);
        for (const std::string& n : c.unknown)
          d.Add(s.where, "metric " + s.id + ": '" + n + "' is no metric defined before it" + DidYouMean(n, defined));
        if (!c.ok()) continue;
        item->dimension = c.dimension.any ? item->unit.dimension : c.dimension.dimension;
        item->expr_program = std::move(c.program);
      } else if (s.take == "equivalent_fraction") {
        item->dimension = Dimension();
        item->is_fraction = true;
        CompileFraction(*item, signal_dimension, model, d);
      } else {
        item->dimension = signal_dimension;
      }
      if (!s.report_if.empty()) CompileReport(*item, d);
    } catch (const std::invalid_argument& e) {
      d.Add(s.where, "metric " + s.id + ": " + e.what());
      continue;
    }
    if (s.take == "dominant_frequency") {
      for (std::size_t k = 0; k < recorded.size(); ++k)
        if (recorded[k] == s.signal) item->column = static_cast<int>(k) + 1;
      if (item->column < 0)
        d.Add(s.where, "metric " + s.id + ": a dominant frequency needs '" + s.signal + "' to be recorded");
    }
    if (item->dimension != item->unit.dimension)
      d.Add(s.where, "metric " + s.id + " is " + item->dimension.ToString() + " but its unit " + item->unit.text + " is " +
                         item->unit.dimension.ToString());
    items_.push_back(std::move(item));
  }
  d.ThrowIfAny();
}

void Metrics::Update(double t, const double* y) {
  for (auto& p : items_) {
    Item& m = *p;
    if (!m.accumulates || m.final_only) continue;
    double v = m.is_time ? t : m.value.Evaluate(y);
    bool active = !m.has_when || m.when.Evaluate(y) != 0.0;
    if (active && m.is_fraction) {
      m.speeds.push_back(m.speed.Evaluate(y));
      m.available.push_back(v);
      m.others.push_back(m.other.Evaluate(y));
    }
    if (!m.started) {
      m.started = true;
      m.initial = v;
    } else if (active && m.active_before) {
      double dt = t - m.last_t;
      m.integral += 0.5 * (v + m.last_y) * dt;
      m.active_time += dt;
    }
    if (active) {
      m.max = std::max(m.max, v);
      m.min = std::min(m.min, v);
      bool below = v < m.spec.level;
      if (m.below && !below && m.active_before) {
        if (m.crossings == 0) m.first_cross = t;
        m.last_cross = t;
        ++m.crossings;
        // Where the straight line between the two steps meets the level: the accepted steps
        // alone would put a wheel lock at the step after it (issue 22: 6.8844 s for 6.8610 s).
        const double located = v == m.last_y ? t : m.last_t + (m.spec.level - m.last_y) / (v - m.last_y) * (t - m.last_t);
        if (std::isnan(m.first_located)) m.first_located = located;
        m.last_located = located;
      }
      m.below = below;
    }
    m.last = v;
    m.last_t = t;
    m.last_y = v;
    m.active_before = active;
  }
}

namespace {
// |sum r_i e^(i w t_i)|^2, the periodogram of r at angular frequency w. The phase advances by
// rotation from sample to sample (a new rotation only where the interval changes), and is
// set exactly every 256 samples so that rounding cannot build up.
double Periodogram(const std::vector<double>& t, const std::vector<double>& r, double w) {
  std::complex<double> sum = 0.0, phase = 0.0, rotation = 1.0;
  double rotation_dt = -1.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (i % 256 == 0) phase = std::polar(1.0, w * t[i]);
    sum += r[i] * phase;
    if (i + 1 == t.size()) break;
    const double dt = t[i + 1] - t[i];
    if (std::abs(dt - rotation_dt) > 1e-12 * std::abs(dt)) {
      rotation = std::polar(1.0, w * dt);
      rotation_dt = dt;
    }
    phase *= rotation;
  }
  return std::norm(sum);
}

// The frequency of the largest spectral peak of a uniformly sampled series, its mean and
// trend (a least-squares cubic in time: a stop's loads drift with speed as lift and drag
// fall, and a straight line leaves that drift to dominate the low end) removed, between f_min (or two cycles over the record) and the Nyquist
// frequency: the largest bin of an FFT zero-padded to at least twice the record (so bins are
// at most half the resolution 1/span apart), then a golden-section search of the exact
// periodogram within a bin either side.
double DominantFrequency(const std::vector<double>& t, const std::vector<double>& y, double f_min, double* f_floor) {
  const std::size_t n = t.size();
  if (n < 8) return 0.0;
  const double nn = static_cast<double>(n);
  const double span = t.back() - t.front(), dt = span / (nn - 1), mid = 0.5 * (t.front() + t.back());
  // Cubic in s = (t - mid)/(span/2), in [-1, 1], fitted by QR for conditioning.
  Eigen::MatrixXd basis(n, 4);
  Eigen::VectorXd values(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double x = (t[i] - mid) / (0.5 * span);
    basis(static_cast<Eigen::Index>(i), 0) = 1.0;
    basis(static_cast<Eigen::Index>(i), 1) = x;
    basis(static_cast<Eigen::Index>(i), 2) = x * x;
    basis(static_cast<Eigen::Index>(i), 3) = x * x * x;
    values(static_cast<Eigen::Index>(i)) = y[i];
  }
  const Eigen::VectorXd trend = basis * basis.colPivHouseholderQr().solve(values);
  std::vector<double> r(n);
  for (std::size_t i = 0; i < n; ++i) r[i] = y[i] - trend(static_cast<Eigen::Index>(i));
  const double f_lo = std::max(2.0 / span, f_min), f_hi = 0.5 / dt;
  *f_floor = f_lo;
  if (!(f_lo < f_hi)) return 0.0;
  std::size_t padded = 1;
  while (padded < 2 * n) padded *= 2;
  std::vector<double> input(padded, 0.0);
  std::copy(r.begin(), r.end(), input.begin());
  std::vector<std::complex<double>> spectrum;
  Eigen::FFT<double> fft;
  fft.fwd(spectrum, input);
  const double bin = 1.0 / (static_cast<double>(padded) * dt);
  double best_f = f_lo, best_p = -1.0;
  for (std::size_t k = 0; k <= padded / 2; ++k) {
    const double f = static_cast<double>(k) * bin;
    if (f < f_lo || f > f_hi) continue;
    const double p = std::norm(spectrum[k]);
    if (p > best_p) { best_p = p; best_f = f; }
  }
  auto power = [&](double f) { return Periodogram(t, r, 2 * std::numbers::pi * f); };
  // Golden-section search: each step keeps one inner point and its power, so one new
  // evaluation a step; 40 steps narrow the two bins to 2*0.618^40 = 9e-9 of a bin.
  constexpr double kInverseGolden = 0.6180339887498949;
  double a = std::max(f_lo, best_f - bin), b = std::min(f_hi, best_f + bin);
  double m1 = b - kInverseGolden * (b - a), m2 = a + kInverseGolden * (b - a);
  double p1 = power(m1), p2 = power(m2);
  for (int k = 0; k < 40; ++k) {
    if (p1 > p2) {
      b = m2;
      m2 = m1, p2 = p1;
      m1 = b - kInverseGolden * (b - a), p1 = power(m1);
    } else {
      a = m1;
      m1 = m2, p1 = p2;
      m2 = a + kInverseGolden * (b - a), p2 = power(m2);
    }
  }
  return 0.5 * (a + b);
}

// The fraction eta for which the integral of v dv/(other + eta*available) along the sampled
// path (trapezoids; a speed gained counts against) equals `target`. The distance falls as eta
// grows: bracketed by doubling, then bisected to 1e-12. NaN if no eta gives it; a path where
// the deceleration is not positive for some eta is infinitely long for it.
double EquivalentFraction(const std::vector<double>& v, const std::vector<double>& available,
                          const std::vector<double>& other, double target) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  if (v.size() < 2 || !(target > 0.0)) return nan;
  auto distance = [&](double eta) {
    double x = 0.0;
    for (std::size_t i = 1; i < v.size(); ++i) {
      const double d0 = other[i - 1] + eta * available[i - 1], d1 = other[i] + eta * available[i];
      if (!(d0 > 0.0 && d1 > 0.0)) return inf;
      x += 0.5 * (v[i - 1] / d0 + v[i] / d1) * (v[i - 1] - v[i]);
    }
    return x;
  };
  double lo = 0.0, hi = 1.0;
  while (distance(hi) > target && hi < 1e6) lo = hi, hi *= 2;
  if (distance(hi) > target) return nan;
  for (int k = 0; k < 200 && hi - lo > 1e-12 * hi; ++k) {
    const double mid = 0.5 * (lo + hi);
    (distance(mid) > target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}
}  // namespace

std::vector<MetricValue> Metrics::Finish(double t_end, const double* y_end, const std::vector<std::vector<double>>& rows) {
  for (auto& p : items_)
    if (p->final_only) p->last = p->is_time ? t_end : p->value.Evaluate(y_end);
  std::vector<double> values(items_.size(), 0.0);
  std::vector<MetricValue> out;
  for (std::size_t k = 0; k < items_.size(); ++k) {
    const Item& m = *items_[k];
    const std::string& take = m.spec.take;
    double v = 0.0;
    std::string note;
    if (take == "initial") v = m.initial;
    else if (take == "final") v = m.last;
    else if (take == "max") v = m.max;
    else if (take == "min") v = m.min;
    else if (take == "mean") v = m.active_time > 0 ? m.integral / m.active_time : m.last;
    else if (take == "integral") v = m.integral;
    else if (take == "rising_count") v = static_cast<double>(m.crossings);
    else if (take == "first_time" || take == "last_time") {
      v = take == "first_time" ? m.first_located : m.last_located;
      if (std::isnan(v)) note = "never rose through its level";
    }
    else if (take == "rising_rate") v = m.crossings > 1 ? static_cast<double>(m.crossings - 1) / (m.last_cross - m.first_cross) : 0.0;
    else if (take == "dominant_frequency") {
      std::vector<double> t, y;
      for (const auto& row : rows) {
        t.push_back(row[0]);
        y.push_back(row[static_cast<std::size_t>(m.column)]);
      }
      double floor = 0.0;
      v = DominantFrequency(t, y, m.spec.level, &floor);
      note = FrequencyNote(m.spec, v, floor);
    } else if (take == "expr") {
      v = m.expr_program.Evaluate(values.data());
    } else if (take == "equivalent_fraction") {
      v = EquivalentFraction(m.speeds, m.available, m.others, values[m.target]);
    }
    values[k] = v;
    if (m.has_report && m.report_program.Evaluate(values.data()) != 0.0) note = m.spec.report;
    out.push_back(MetricValue{m.spec.id, m.spec.name, m.unit.FromInternal(values[k]), m.unit, note, m.spec.stop_only,
                              m.spec.not_stopped_say});
  }
  return out;
}

}  // namespace skidflow
