#include "seakeep/hullgen/pdstrip_offsets.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "seakeep/core/error.hpp"
#include "seakeep/core/validate.hpp"
#include "text_tokens.hpp"

namespace seakeep::hullgen {

using core::InputError;

namespace {

// The list-directed input as a stream of words with their lines.
class Words {
 public:
  Words(std::istream& in, std::string source) : source_(std::move(source)) {
    for (auto& l : detail::read_lines(in, false))
      for (auto& w : l.words) words_.push_back({std::move(w), l.number});
  }
  const detail::Token& next(const std::string& field) {
    if (at_ >= words_.size())
      throw InputError(core::file_line(source_, words_.empty() ? 0 : words_.back().line), field,
                       "the file ends before this value");
    return words_[at_++];
  }
  double number(const std::string& field) {
    const auto& t = next(field);
    return detail::parse_number(t.text, source_, t.line, field);
  }
  long count(const std::string& field, long minimum, long maximum) {
    const auto& t = next(field);
    return detail::parse_count(t.text, source_, t.line, field, minimum, maximum);
  }
  long line() const { return at_ == 0 ? 0 : words_[at_ - 1].line; }
  bool done() const { return at_ >= words_.size(); }
  const std::string& source() const { return source_; }

 private:
  std::string source_;
  std::vector<detail::Token> words_;
  std::size_t at_ = 0;
};

// Fortran logical: T, F, .true., .false., true, false (any case).
bool logical(const detail::Token& t, const std::string& source) {
  std::string w = t.text;
  std::transform(w.begin(), w.end(), w.begin(), [](unsigned char c) { return std::tolower(c); });
  w.erase(std::remove(w.begin(), w.end(), '.'), w.end());
  if (w == "t" || w == "true") return true;
  if (w == "f" || w == "false") return false;
  throw InputError(core::file_line(source, t.line), "sym", "'" + t.text + "' is not a logical (T or F)");
}

}  // namespace

Hull parse_pdstrip_sections(std::istream& in, const std::string& source, double unit_scale) {
  Words w(in, source);
  const long nse = w.count("nse", 2, 100000);
  const bool sym = logical(w.next("sym"), source);
  const double tg = w.number("tg");
  if (!(tg > 0.0)) throw InputError(core::file_line(source, w.line()), "tg", "reference draft must be > 0");
  Hull hull;
  hull.name = source;
  std::vector<std::vector<long>> lines;
  for (long s = 0; s < nse; ++s) {
    const double x = w.number("x");
    const long station_line = w.line();
    if (!hull.stations.empty() && !(x * unit_scale > hull.stations.back().x))
      throw InputError(core::file_line(source, station_line), "x",
                       "value " + core::check::number(x) + " does not increase from the previous station's " +
                           core::check::number(hull.stations.back().x / unit_scale) + " (non-monotone stations)");
    const long nof = w.count("nof", 2, 100000);
    const long ngap = w.count("ngap", 0, nof);
    if (ngap > 0)
      throw InputError(core::file_line(source, w.line()), "ngap",
                       "sections with gaps (several pieces) are not supported: give one demihull with a "
                       "separation in the native offsets format");
    std::vector<double> y(static_cast<std::size_t>(nof)), z(y.size());
    std::vector<long> line_of(y.size());
    for (std::size_t k = 0; k < y.size(); ++k) {
      y[k] = w.number("y");
      line_of[k] = w.line();
    }
    for (std::size_t k = 0; k < z.size(); ++k) z[k] = w.number("z");
    std::size_t first = 0;
    if (!sym) {
      // Starboard waterline over the keel to the port waterline: keep the port half when the
      // section mirrors itself point by point.
      const double tol = 1e-6 + 1e-4 * (*std::max_element(y.begin(), y.end()) - *std::min_element(y.begin(), y.end()));
      for (std::size_t k = 0; k < y.size(); ++k) {
        const std::size_t m = y.size() - 1 - k;
        if (std::abs(y[k] + y[m]) > tol || std::abs(z[k] - z[m]) > tol)
          throw InputError(core::file_line(source, line_of[k]), "y",
                           "asymmetric section at x = " + core::check::number(x) +
                               " (point " + std::to_string(k + 1) + " does not mirror point " + std::to_string(m + 1) +
                               "): seakeep sections are symmetric");
      }
      first = y.size() / 2;
    }
    Station st{x * unit_scale, {}};
    lines.emplace_back();
    for (std::size_t k = first; k < y.size(); ++k) {
      st.points.push_back({y[k] * unit_scale, z[k] * unit_scale, false});
      lines.back().push_back(line_of[k]);
    }
    if (st.points.size() < 2) lines.back().assign(1, station_line);
    hull.stations.push_back(std::move(st));
  }
  if (!w.done()) throw InputError(core::file_line(source, w.line()), "nse", "more values than nse sections hold");
  check_hull(hull, source, lines);
  return hull;
}

}  // namespace seakeep::hullgen
