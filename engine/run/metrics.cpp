#include "engine/run/metrics.h"

#include <cmath>
#include <complex>
#include <limits>
#include <numbers>

#include <unsupported/Eigen/FFT>

#include "engine/core/error.h"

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
  std::unique_ptr<Expression> expr;  // for take == expr, over earlier metrics
  ExpressionProgram expr_program;
  // accumulators
  bool started = false, active_before = false, below = true;
  double initial = 0, last = 0, max = -std::numeric_limits<double>::infinity();
  double min = std::numeric_limits<double>::infinity(), integral = 0, active_time = 0;
  double last_t = 0, last_y = 0, first_cross = 0, last_cross = 0;
  long crossings = 0;
};

Metrics::~Metrics() = default;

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
          Expression e(s.signal);
          std::vector<std::string> unknown = e.Resolve(signal_resolver);
          for (const std::string& n : unknown) d.Add(s.where, "metric " + s.id + ": no signal '" + n + "'");
          if (!unknown.empty()) continue;
          DimensionInfo dim = e.InferDimension();
          signal_dimension = dim.dimension;
          e.FoldConstants();
          item->value = ExpressionProgram(e);
        }
      }
      if (!s.when.empty()) {
        Expression w(s.when);
        std::vector<std::string> unknown = w.Resolve(signal_resolver);
        for (const std::string& n : unknown) d.Add(s.where, "metric " + s.id + ": the while condition names '" + n + "', no signal");
        if (unknown.empty()) {
          w.InferDimension();
          w.FoldConstants();
          item->when = ExpressionProgram(w);
          item->has_when = true;
        }
      }
      if (s.take == "integral") item->dimension = signal_dimension * Dimension::Time();
      else if (s.take == "rising_count") item->dimension = Dimension();
      else if (s.take == "rising_rate" || s.take == "dominant_frequency") item->dimension = Dimension() / Dimension::Time();
      else if (s.take == "expr") {
        item->expr = std::make_unique<Expression>(s.expr);
        std::vector<std::string> unknown = item->expr->Resolve([&](const std::string& name) -> std::optional<Expression::Binding> {
          for (std::size_t k = 0; k < items_.size(); ++k)
            if (items_[k]->spec.id == name) return Expression::Binding{true, 0.0, static_cast<int>(k), items_[k]->dimension};
          return std::nullopt;
        });
        for (const std::string& n : unknown) d.Add(s.where, "metric " + s.id + ": '" + n + "' is no metric defined before it");
        if (!unknown.empty()) continue;
        DimensionInfo dim = item->expr->InferDimension();
        item->dimension = dim.any ? item->unit.dimension : dim.dimension;
        item->expr->FoldConstants();
        item->expr_program = ExpressionProgram(*item->expr);
      } else {
        item->dimension = signal_dimension;
      }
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
// linear trend removed, between f_min (or two cycles over the record) and the Nyquist
// frequency: the largest bin of an FFT zero-padded to at least twice the record (so bins are
// at most half the resolution 1/span apart), then a golden-section search of the exact
// periodogram within a bin either side.
double DominantFrequency(const std::vector<double>& t, const std::vector<double>& y, double f_min) {
  const std::size_t n = t.size();
  if (n < 8) return 0.0;
  double st = 0, sy = 0, stt = 0, sty = 0;
  for (std::size_t i = 0; i < n; ++i) {
    st += t[i]; sy += y[i]; stt += t[i] * t[i]; sty += t[i] * y[i];
  }
  double nn = static_cast<double>(n);
  double slope = (nn * sty - st * sy) / (nn * stt - st * st), offset = (sy - slope * st) / nn;
  std::vector<double> r(n);
  for (std::size_t i = 0; i < n; ++i) r[i] = y[i] - offset - slope * t[i];
  const double span = t.back() - t.front(), dt = span / (nn - 1);
  const double f_lo = std::max(2.0 / span, f_min), f_hi = 0.5 / dt;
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
    if (take == "initial") v = m.initial;
    else if (take == "final") v = m.last;
    else if (take == "max") v = m.max;
    else if (take == "min") v = m.min;
    else if (take == "mean") v = m.active_time > 0 ? m.integral / m.active_time : m.last;
    else if (take == "integral") v = m.integral;
    else if (take == "rising_count") v = static_cast<double>(m.crossings);
    else if (take == "rising_rate") v = m.crossings > 1 ? static_cast<double>(m.crossings - 1) / (m.last_cross - m.first_cross) : 0.0;
    else if (take == "dominant_frequency") {
      std::vector<double> t, y;
      for (const auto& row : rows) {
        t.push_back(row[0]);
        y.push_back(row[static_cast<std::size_t>(m.column)]);
      }
      v = DominantFrequency(t, y, m.spec.level);
    } else if (take == "expr") {
      v = m.expr_program.Evaluate(values.data());
    }
    values[k] = v;
    out.push_back(MetricValue{m.spec.id, m.spec.name, m.unit.FromInternal(values[k]), m.unit});
  }
  return out;
}

}  // namespace skidflow
