#include "lti_json.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <vector>

#include <fmt/core.h>

#include "cli_support.hpp"
#include "microrov/lti/minreal.hpp"
#include "microrov/lti/transfer_matrix.hpp"

namespace microrov::cli {

namespace {

using nlohmann::json;

// "1 row", "2 rows", "1 entry", "3 entries".
std::string count(Eigen::Index n, const std::string& what) {
  if (n == 1) return "1 " + what;
  return fmt::format("{} {}", n, what.back() == 'y' ? what.substr(0, what.size() - 1) + "ies" : what + "s");
}

std::string fmt_ts(double ts) { return fmt::format("{:g}", ts); }

// The file's name in messages, and the field at fault.
// Bounds on what a model file may ask for: the analysis is O(n^3) in the states per Hamiltonian,
// so an absurd model would run for hours instead of being refused.
constexpr std::uintmax_t max_file_bytes = 16u << 20;
constexpr Eigen::Index max_states = 200, max_channels = 16;

struct Where {
  const std::string& file;
  [[noreturn]] void fail(const std::string& what) const { throw InputError(file + ": " + what); }
};

double finite_number(const json& j, const std::string& field, const Where& w) {
  if (!j.is_number()) w.fail(field + " is not a number (" + std::string(j.type_name()) + ")");
  const double v = j.get<double>();
  if (!std::isfinite(v)) w.fail(field + " is not a finite number");
  return v;
}

// A matrix as an array of rows of numbers; [] is 0 x 0.
Eigen::MatrixXd matrix(const json& j, const std::string& name, const Where& w) {
  if (!j.is_array()) w.fail(name + " is not an array of rows (" + std::string(j.type_name()) + ")");
  const auto rows = static_cast<Eigen::Index>(j.size());
  Eigen::Index cols = 0;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const std::string row = fmt::format("{}[{}]", name, i);
    if (!j[i].is_array()) w.fail(row + " is not an array of numbers (a row of " + name + ")");
    const auto c = static_cast<Eigen::Index>(j[i].size());
    if (i == 0) cols = c;
    else if (c != cols) w.fail(fmt::format("{} is not rectangular: row {} has {}, row 0 has {}", name, i, count(c, "entry"), count(cols, "entry")));
  }
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index r = 0; r < rows; ++r)
    for (Eigen::Index c = 0; c < cols; ++c)
      m(r, c) = finite_number(j[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)], fmt::format("{}[{}][{}]", name, r, c), w);
  return m;
}

const json& field(const json& j, const std::string& name, const Where& w) {
  const auto it = j.find(name);
  if (it == j.end()) w.fail("missing field " + name);
  return *it;
}

std::optional<double> sample_time(const json& j, const std::string& name, const Where& w) {
  const auto it = j.find("ts");
  if (it == j.end()) return std::nullopt;
  const double ts = finite_number(*it, name, w);
  if (ts < 0.0) w.fail(name + " is " + fmt_ts(ts) + ": give 0 (continuous) or a positive sample time in seconds");
  return ts;
}

lti::StateSpace state_space(const json& j, double ts, const Where& w) {
  Eigen::MatrixXd a = matrix(field(j, "A", w), "A", w), b = matrix(field(j, "B", w), "B", w), c = matrix(field(j, "C", w), "C", w),
                  d = matrix(field(j, "D", w), "D", w);
  if (a.rows() != a.cols()) w.fail(fmt::format("A is {} x {}; it must be square", a.rows(), a.cols()));
  const Eigen::Index n = a.rows();
  if (n == 0) {  // a static gain: B and C may be written [], their sizes are D's
    if (b.rows() == 0 && b.cols() == 0) b.resize(0, d.cols());
    if (c.rows() == 0 && c.cols() == 0) c.resize(d.rows(), 0);
  }
  if (b.rows() != n) w.fail(fmt::format("B has {}, A has {}", count(b.rows(), "row"), n));
  if (c.cols() != n) w.fail(fmt::format("C has {}, A has {}", count(c.cols(), "column"), n));
  if (d.rows() != c.rows()) w.fail(fmt::format("D has {}, C has {}", count(d.rows(), "row"), c.rows()));
  if (d.cols() != b.cols()) w.fail(fmt::format("D has {}, B has {}", count(d.cols(), "column"), b.cols()));
  if (d.rows() == 0 || d.cols() == 0) w.fail("D is empty: the model has no inputs or no outputs");
  return lti::StateSpace(a, b, c, d, ts);
}

lti::Poly coefficients(const json& j, const std::string& name, const Where& w) {
  if (j.is_number()) return {finite_number(j, name, w)};
  if (!j.is_array()) w.fail(name + " is not an array of numbers (" + std::string(j.type_name()) + ")");
  if (j.empty()) w.fail(name + " is empty");
  lti::Poly p;
  for (std::size_t i = 0; i < j.size(); ++i) p.push_back(finite_number(j[i], fmt::format("{}[{}]", name, i), w));
  return p;
}

lti::StateSpace transfer_matrix(const json& j, std::optional<double> ts, const Where& w) {
  const json& tf = field(j, "tf", w);
  if (!tf.is_array() || tf.empty()) w.fail("tf is not a non-empty array of rows of {num, den}");
  // One sample time for every entry: the file's ts, or else entry [0][0]'s.
  std::optional<double> ref = ts;
  std::string ref_name = "ts";
  if (static_cast<Eigen::Index>(tf.size()) > max_channels || (tf[0].is_array() && static_cast<Eigen::Index>(tf[0].size()) > max_channels))
    w.fail(fmt::format("tf has more than {} rows or columns; at most {} channels are analysed", max_channels, max_channels));
  std::vector<std::vector<lti::TransferFunction>> g;
  Eigen::Index realised = 0;  // states before the minimal realisation
  for (std::size_t i = 0; i < tf.size(); ++i) {
    const std::string row = fmt::format("tf[{}]", i);
    if (!tf[i].is_array() || tf[i].empty()) w.fail(row + " is not a non-empty array of {num, den}");
    if (tf[i].size() != tf[0].size())
      w.fail(fmt::format("tf is not rectangular: row {} has {}, row 0 has {}", i, count(static_cast<Eigen::Index>(tf[i].size()), "entry"),
                         count(static_cast<Eigen::Index>(tf[0].size()), "entry")));
    std::vector<lti::TransferFunction> entries;
    for (std::size_t k = 0; k < tf[i].size(); ++k) {
      const std::string at = fmt::format("tf[{}][{}]", i, k);
      const json& e = tf[i][k];
      if (!e.is_object()) w.fail(at + " is not an object {num, den}");
      const std::optional<double> own = sample_time(e, at + ".ts", w);
      const double ets = own ? *own : ts.value_or(0.0);
      if (!ref) {
        ref = ets;
        ref_name = at + ".ts";
      } else if (ets != *ref) {
        w.fail(fmt::format("{}.ts is {}, {} is {}: one sample time for the whole matrix", at, fmt_ts(ets), ref_name, fmt_ts(*ref)));
      }
      const lti::Poly num = coefficients(field(e, "num", w), at + ".num", w);
      const lti::Poly den = coefficients(field(e, "den", w), at + ".den", w);
      if (den.front() == 0.0) w.fail(at + ".den: the leading coefficient is 0");
      const lti::TransferFunction t(num, den, ets);
      if (!t.is_proper())
        w.fail(fmt::format("{} is improper (numerator degree {}, denominator degree {})", at, t.num().size() - 1, t.den().size() - 1));
      realised += t.order();
      if (realised > 4 * max_states)
        w.fail(fmt::format("{}: the entries so far have {} states; at most {} (realised entry by entry) are analysed", at, realised,
                           4 * max_states));
      entries.push_back(t);
    }
    g.push_back(std::move(entries));
  }
  return lti::minreal(lti::realize(g));
}

// A continuous PI per channel, u_i = kp_i e_i + ki_i int e_i: an integrator only where ki_i != 0.
lti::StateSpace diagonal_pi(const json& pi, json& gains, const Where& w) {
  if (!pi.is_array() || pi.empty()) w.fail("pi is not a non-empty array of {kp, ki}");
  const auto n = static_cast<Eigen::Index>(pi.size());
  std::vector<double> kp, ki;
  gains = json::array();
  for (std::size_t i = 0; i < pi.size(); ++i) {
    const std::string at = fmt::format("pi[{}]", i);
    if (!pi[i].is_object()) w.fail(at + " is not an object {kp, ki}");
    kp.push_back(finite_number(field(pi[i], "kp", w), at + ".kp", w));
    ki.push_back(finite_number(field(pi[i], "ki", w), at + ".ki", w));
    gains.push_back({{"kp", kp.back()}, {"ki", ki.back()}});
  }
  const auto q = static_cast<Eigen::Index>(std::count_if(ki.begin(), ki.end(), [](double k) { return k != 0.0; }));
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(q, q), b = Eigen::MatrixXd::Zero(q, n), c = Eigen::MatrixXd::Zero(n, q),
                  d = Eigen::MatrixXd::Zero(n, n);
  Eigen::Index s = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    d(i, i) = kp[static_cast<std::size_t>(i)];
    if (ki[static_cast<std::size_t>(i)] == 0.0) continue;
    b(s, i) = 1.0;
    c(i, s) = ki[static_cast<std::size_t>(i)];
    ++s;
  }
  return lti::StateSpace(a, b, c, d, 0.0);
}

std::string read_text(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(path + ": cannot read the file (it is a directory)");
  const auto size = fs::file_size(path, ec);
  if (!ec && size > max_file_bytes)
    throw InputError(fmt::format("{}: {} bytes; a model file is at most {} bytes", path, size, max_file_bytes));
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(path + ": cannot read the file (" + std::strerror(errno) + ")");
  std::stringstream ss;
  ss << f.rdbuf();
  if (f.bad()) throw InputError(path + ": cannot read the file");
  return ss.str();
}

}  // namespace

LtiFile read_lti_json(const std::string& path, bool allow_pi) {
  const Where w{path};
  json j;
  try {
    j = json::parse(read_text(path));
  } catch (const json::exception& e) {  // a syntax error, or a number beyond double's range
    std::string what = e.what();
    const std::size_t at = what.find("] ");
    if (what.rfind("[json.exception", 0) == 0 && at != std::string::npos) what = what.substr(at + 2);
    std::replace(what.begin(), what.end(), '\n', ' ');
    w.fail("invalid JSON: " + what);
  }
  if (!j.is_object()) w.fail("expected a JSON object, not " + std::string(j.type_name()));
  const int forms = static_cast<int>(j.contains("A")) + static_cast<int>(j.contains("tf")) + static_cast<int>(j.contains("pi"));
  if (forms > 1) w.fail("give one of A, B, C, D (state space), tf (transfer matrix) or pi (PI controller), not several");
  const std::optional<double> ts = sample_time(j, "ts", w);
  LtiFile out{lti::StateSpace(Eigen::MatrixXd(0, 0), Eigen::MatrixXd(0, 1), Eigen::MatrixXd(1, 0), Eigen::MatrixXd::Zero(1, 1)), "", nullptr};
  if (j.contains("pi")) {
    if (!allow_pi) w.fail("pi: the PI form is for controllers only; give the plant as A, B, C, D or tf");
    if (ts && *ts != 0.0) w.fail("ts is " + fmt_ts(*ts) + ": the PI form is continuous");
    out.form = "pi";
    out.model = diagonal_pi(j["pi"], out.pi, w);
  } else if (j.contains("tf")) {
    out.form = "transfer_matrix";
    out.model = transfer_matrix(j, ts, w);
  } else if (j.contains("A")) {
    out.form = "state_space";
    out.model = state_space(j, ts.value_or(0.0), w);
  } else {
    w.fail(std::string("expected a state space (A, B, C, D), a transfer matrix (tf)") + (allow_pi ? " or a PI form (pi)" : ""));
  }
  if (out.model.order() > max_states)
    w.fail(fmt::format("{} states; at most {} are analysed", out.model.order(), max_states));
  if (out.model.inputs() > max_channels || out.model.outputs() > max_channels)
    w.fail(fmt::format("{} x {} channels; at most {} are analysed", out.model.outputs(), out.model.inputs(), max_channels));
  return out;
}

}  // namespace microrov::cli
