#include "io/report_format.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string_view>
#include <system_error>
#include <vector>

namespace hexaglide::io {

char* write_shortest(char* out, double value) { return std::to_chars(out, out + kShortestChars, value).ptr; }

std::string shortest(double value) {
  char text[kShortestChars];
  return std::string(text, write_shortest(text, value));
}

std::string rate_text(double period) {
  double rate = 1.0 / period;
  if (const double whole = std::round(rate); std::abs(rate - whole) <= 1e-9 * whole) rate = whole;
  return rate >= 1000.0 ? shortest(rate / 1000.0) + " kHz" : shortest(rate) + " Hz";
}

std::string significant(double value, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*g", digits, value);
  return text;
}

std::string rounded(double value, int decimals) {
  char text[64];
  const int n = std::snprintf(text, sizeof text, "%.*f", decimals, value);
  // Only astronomically large values do not fit; %g keeps them short, as in fixed().
  if (n < 0 || static_cast<std::size_t>(n) >= sizeof text) return significant(value);
  std::string_view v(text, static_cast<std::size_t>(n));
  if (v.find('.') != std::string_view::npos) {
    while (v.ends_with('0')) v.remove_suffix(1);
    if (v.ends_with('.')) v.remove_suffix(1);
  }
  // Built from a view, never assigned a literal: GCC 12's false -Wrestrict (PR 105329).
  return std::string(v == "-0" ? v.substr(1) : v);
}

std::string typed(std::span<const double> values) {
  std::string s = "[";
  for (std::size_t i = 0; i < values.size(); ++i) (s += i == 0 ? "" : ", ") += shortest(values[i]);
  return s + "]";
}

std::string typed_number(double value) {
  std::string s = shortest(value);
  // std::to_chars writes at least two exponent digits and its sign: "1e-09", "1e+06".
  const std::size_t e = s.find('e');
  if (e == std::string::npos) return s;
  std::string exponent = s.substr(e + 1);
  const bool negative = exponent.front() == '-';
  if (exponent.front() == '-' || exponent.front() == '+') exponent.erase(0, 1);
  exponent.erase(0, std::min(exponent.find_first_not_of('0'), exponent.size() - 1));
  return s.substr(0, e + 1) + (negative ? "-" : "") + exponent;
}

std::string typed_angle(double value) {
  for (int d : {1, 2, 3, 4, 6, 12})
    if (value == std::numbers::pi / d) return d == 1 ? std::string("pi") : "pi/" + std::to_string(d);
  return typed_number(value);
}

std::string fixed_bound(double value, int decimals, BoundSide side) {
  // The exact expansion: a double's fraction has at most 1074 decimals (2^-1074), its integer
  // part at most 309 digits.
  constexpr int kExact = 1074;
  decimals = std::clamp(decimals, 0, kExact);
  if (!std::isfinite(value)) return fixed(value, decimals);
  char text[kExact + 320];
  const auto [end, error] = std::to_chars(text, text + sizeof text, value, std::chars_format::fixed, kExact);
  if (error != std::errc()) return fixed(value, decimals);  // cannot happen: the buffer fits any double
  std::string_view all(text, static_cast<std::size_t>(end - text));
  bool negative = all.front() == '-';
  if (negative) all.remove_prefix(1);
  const std::size_t point = all.find('.');
  const bool inexact = all.find_first_not_of('0', point + 1 + static_cast<std::size_t>(decimals)) != all.npos;
  std::string digits(all.substr(0, decimals == 0 ? point : point + 1 + static_cast<std::size_t>(decimals)));
  // Cutting the digits moved the value towards 0; a lower bound of a negative value and an upper
  // bound of a positive one go one unit of the last decimal away from 0 instead.
  if (inexact && negative == (side == BoundSide::lower)) {
    std::size_t k = digits.size();
    for (; k > 0; --k) {
      char& c = digits[k - 1];
      if (c == '.') continue;
      if (c != '9') {
        ++c;
        break;
      }
      c = '0';
    }
    if (k == 0) digits.insert(digits.begin(), '1');
  }
  if (digits.find_first_not_of("0.") == std::string::npos) negative = false;  // no "-0.0000"
  return negative ? "-" + digits : digits;
}

std::string fixed(double value, int decimals) {
  char buffer[64];
  const int n = std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  if (n >= 0 && static_cast<std::size_t>(n) < sizeof buffer) {
    // A small negative value rounds to zero: "0.0000", not "-0.0000" (nor -0 itself).
    const std::string_view text(buffer, static_cast<std::size_t>(n));
    if (text.starts_with('-') && text.find_first_not_of("-0.") == std::string_view::npos)
      return std::string(text.substr(1));
    return buffer;
  }
  // Only astronomically large values get here; %g keeps them short.
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

std::string format_error(double value) {
  if (value == 0.0) return "0";
  if (!std::isfinite(value) || std::abs(value) >= 1e-3) return fixed(value, 4);
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2e", value);
  return buffer;
}

std::string format_vector(std::span<const double> values, int decimals) {
  std::string s = "[";
  for (std::size_t i = 0; i < values.size(); ++i) (s += i == 0 ? "" : ", ") += fixed(values[i], decimals);
  return s + "]";
}

std::string format_vector(const Vector3& v, int decimals) { return format_vector(std::span(v.data(), 3), decimals); }

std::string format_vector(const Vector6& v, int decimals) { return format_vector(std::span(v.data(), 6), decimals); }

std::string format_matrix(const Matrix6& m) {
  std::vector<std::string> cells;
  std::size_t width = 10;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      // A value that rounds to -0.0000 prints as 0.0000 (fixed), as MATLAB does.
      cells.push_back(fixed(m(i, j), 4));
      width = std::max(width, cells.back().size() + 1);
    }
  std::string s;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      const std::string& c = cells[static_cast<std::size_t>(i * 6 + j)];
      s.append(width - c.size(), ' ');
      s += c;
    }
    s += '\n';
  }
  return s;
}

std::string describe_faults(const IkResult& ik) {
  // Legs with the same fault are named together: "legs 1, 2, 6: ...; leg 4: ...".
  std::string s;
  for (LegFault fault :
       {LegFault::non_finite_pose, LegFault::no_intersection, LegFault::below_rail, LegFault::above_rail}) {
    std::string legs;
    int count = 0;
    for (int i = 0; i < kLegs; ++i) {
      if (ik.faults[i] != fault) continue;
      (legs += count++ == 0 ? "" : ", ") += std::to_string(i + 1);
    }
    if (count == 0) continue;
    (s += s.empty() ? "" : "; ") += (count == 1 ? "leg " : "legs ") + legs + ": " + std::string(describe(fault));
  }
  return s;
}

namespace {

std::string point_name(int k) {
  const PlatformPoint p = platform_point(k);
  switch (p.kind) {
    case PlatformPointKind::corner: return "corner " + std::to_string(p.index + 1) + " of the platform";
    case PlatformPointKind::short_bar_root: return "the root of the short bar of leg " + std::to_string(p.index + 1);
    case PlatformPointKind::joint: return "the joint of leg " + std::to_string(p.index + 1);
  }
  return "a platform point";
}

}  // namespace

std::string unreachable_reason(const PoseCheck& check) {
  switch (check.fault) {
    case PoseFault::leg: return describe_faults(check.ik);
    case PoseFault::outside_base:
      return std::string(describe(check.fault)) + " (" + point_name(check.point) +
             " at x, y = " + fixed(check.p_W.x(), 4) + ", " + fixed(check.p_W.y(), 4) + " mm)";
    case PoseFault::above_base:
    case PoseFault::below_floor:
      return std::string(describe(check.fault)) + " (" + point_name(check.point) +
             " at z = " + fixed(check.p_W.z(), 4) + " mm)";
    case PoseFault::bar_too_flat:
      return std::string(describe(check.fault)) + " (the bar of leg " + std::to_string(check.leg + 1) + ")";
    default: return std::string(describe(check.fault));
  }
}

PoseJacobian jacobian_at_pose(const Robot& robot, const Pose& q) {
  PoseJacobian j{check_pose(robot, q), std::nullopt, {}};
  if (!j.check.inside()) {
    j.unreachable = unreachable_reason(j.check);
    return j;
  }
  j.analysis = analyse_jacobian(robot, j.check.ik);
  if (!j.analysis) j.unreachable = "a bar is horizontal (an inverse singularity), where Jac is undefined";
  return j;
}

std::string describe_pose(const Pose& q) { return "[x, y, z, rx, ry, rz] = " + format_vector(q, 4) + " (mm, rad)"; }

nlohmann::json finite_or_null(double value) { return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(); }

nlohmann::json to_json(const Vector6& v) { return nlohmann::json(std::vector<double>(v.data(), v.data() + 6)); }

nlohmann::json to_json(const Matrix6& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < 6; ++i) rows.push_back(to_json(Vector6(m.row(i).transpose())));
  return rows;
}

}  // namespace hexaglide::io
