#include "input/values.hpp"

#include <muParser.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <optional>
#include <utility>

// Who does what: the Scanner below splits the text into elements by MATLAB's rules (which are
// not muParser's: muParser knows neither brackets nor white space as a separator) and rejects
// everything that is not a name, number, operator or parenthesis of docs/interface.md, so that
// muParser only ever sees one ASCII element at a time whose positions map back to columns.

namespace hexaglide::app {
namespace {

constexpr std::size_t kNone = std::string_view::npos;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// muParser rejects longer expressions (ecEXPRESSION_TOO_LONG, counting the space it appends).
constexpr std::size_t kMaxExpressionLength = mu::MaxLenExpression - 1;
// Longer texts are cut in messages, so that a 1 MB line does not become a 1 MB message.
constexpr std::size_t kMaxQuoted = 60;

// muParser's built-in '^' is right-associative (2^3^2 = 512); MATLAB's is left-associative
// (64). The text handed to muParser spells power with this operator, defined left-associative.
constexpr char kPower = '#';

using Function1 = double (*)(double);
using Function2 = double (*)(double, double);

/// MATLAB's mod(x, y): the result has the sign of y, and mod(x, 0) = x.
double matlab_mod(double x, double y) {
  if (y == 0.0) return x;
  const double r = std::fmod(x, y);  // exact, unlike x - floor(x / y) * y
  return (r != 0.0 && (r < 0.0) != (y < 0.0)) ? r + y : r;
}

double power(double base, double exponent) { return std::pow(base, exponent); }

struct Function {
  std::string_view name;
  Function1 one = nullptr;  // exactly one of one and two is set
  Function2 two = nullptr;
  int arity() const { return one != nullptr ? 1 : 2; }
};

// Exactly the functions of docs/interface.md, with MATLAB's meaning (log is the natural log);
// muParser's own set is cleared because it lacks floor, ceil and mod and has extras (ln, sinh,
// sum, ...) that MATLAB users would not expect to work.
constexpr std::array kFunctions{
    Function{"sin", [](double x) { return std::sin(x); }},
    Function{"cos", [](double x) { return std::cos(x); }},
    Function{"tan", [](double x) { return std::tan(x); }},
    Function{"asin", [](double x) { return std::asin(x); }},
    Function{"acos", [](double x) { return std::acos(x); }},
    Function{"atan", [](double x) { return std::atan(x); }},
    Function{"atan2", nullptr, [](double y, double x) { return std::atan2(y, x); }},
    Function{"sqrt", [](double x) { return std::sqrt(x); }},
    Function{"exp", [](double x) { return std::exp(x); }},
    Function{"log", [](double x) { return std::log(x); }},
    Function{"abs", [](double x) { return std::fabs(x); }},
    Function{"min", nullptr, [](double a, double b) { return std::fmin(a, b); }},
    Function{"max", nullptr, [](double a, double b) { return std::fmax(a, b); }},
    Function{"floor", [](double x) { return std::floor(x); }},
    Function{"ceil", [](double x) { return std::ceil(x); }},
    Function{"mod", nullptr, matlab_mod},
};

struct Constant {
  std::string_view name;
  double value;
};

// inf and nan are known (as in MATLAB) so that they are reported as values that are not
// finite rather than as unknown names.
constexpr std::array kConstants{
    Constant{"pi", std::numbers::pi},
    Constant{"e", std::numbers::e},
    Constant{"inf", kInf},
    Constant{"Inf", kInf},
    Constant{"nan", kNaN},
    Constant{"NaN", kNaN},
};

/// The variable of force profiles, in s.
constexpr std::string_view kTime = "t";

const Function* find_function(std::string_view name) {
  for (const Function& f : kFunctions) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

bool is_constant(std::string_view name) {
  for (const Constant& c : kConstants) {
    if (c.name == name) return true;
  }
  return false;
}

/// A muParser instance that knows exactly the names of docs/interface.md; `t` (may be null) is the
/// address muParser reads the variable t from.
void configure(mu::Parser& parser, double* t) {
  parser.ClearFun();
  parser.ClearConst();
  for (const Function& f : kFunctions) {
    if (f.one != nullptr) {
      parser.DefineFun(std::string(f.name), f.one);
    } else {
      parser.DefineFun(std::string(f.name), f.two);
    }
  }
  for (const Constant& c : kConstants) parser.DefineConst(std::string(c.name), c.value);
  parser.DefineOprt(std::string(1, kPower), power, mu::prPOW, mu::oaLEFT, /*a_bAllowOpt=*/true);
  if (t != nullptr) parser.DefineVar(std::string(kTime), t);
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_name_start(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool is_name_char(char c) { return is_name_start(c) || is_digit(c); }
bool is_sign(char c) { return c == '+' || c == '-'; }
bool is_utf8_continuation(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }

/// Columns count bytes: every byte before an error is ASCII, because the scanner stops at the
/// first character that is not.
std::string column(std::size_t offset) { return std::to_string(offset + 1); }

/// `text` in quotes, cut to kMaxQuoted bytes (at a character boundary) with "..." after.
std::string quoted_text(std::string_view text) {
  std::size_t cut = text.size();
  if (cut > kMaxQuoted) {
    cut = kMaxQuoted;
    while (cut > 0 && is_utf8_continuation(text[cut])) --cut;
  }
  // Appended piecewise: GCC 12 warns falsely (-Wrestrict, PR 105329) on "'" + std::string.
  std::string out(1, '\'');
  out.append(text.substr(0, cut));
  out.append(cut < text.size() ? "...'" : "'");
  return out;
}

/// The token that starts at `offset`, for a message: a name or number, or one character
/// (a whole UTF-8 sequence; control characters as \xNN).
std::string quoted_token(std::string_view text, std::size_t offset) {
  if (offset >= text.size()) return "''";
  const char c = text[offset];
  std::size_t end = offset + 1;
  if (is_name_char(c) || c == '.') {
    while (end < text.size() && (is_name_char(text[end]) || text[end] == '.')) ++end;
  } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7F) {
    static constexpr char kHex[] = "0123456789ABCDEF";
    const auto byte = static_cast<unsigned char>(c);
    return std::string("'\\x") + kHex[byte >> 4] + kHex[byte & 0xF] + "'";
  } else {
    while (end < text.size() && is_utf8_continuation(text[end])) ++end;
  }
  return quoted_text(text.substr(offset, end - offset));
}

[[noreturn]] void fail(const std::string& what, std::size_t offset) {
  throw ValueError(what + " at column " + column(offset));
}

[[noreturn]] void fail_not_finite(std::string_view source, std::size_t offset) {
  throw ValueError("value at column " + column(offset) + " is not finite: " + quoted_text(source));
}

[[noreturn]] void fail_incomplete(std::string_view source, std::size_t offset) {
  throw ValueError("expression at column " + column(offset) + " is incomplete: " + quoted_text(source));
}

/// One element of a vector: bytes [begin, end) of the text, without surrounding white space.
struct Element {
  std::size_t begin = 0;
  std::size_t end = 0;
  bool uses_time = false;
};

/// Splits a value into elements by MATLAB's rules (docs/interface.md "What a value may be") and
/// rejects, with its column, anything muParser should not see: unknown names, characters
/// outside the grammar, unbalanced brackets or parentheses, wrong argument counts.
class Scanner {
 public:
  Scanner(std::string_view text, bool allow_time) : text_(text), allow_time_(allow_time) {}

  std::vector<Element> run() {
    skip_space();
    if (i_ == text_.size()) throw ValueError("empty value");
    const bool bracketed = text_[i_] == '[';
    if (bracketed) ++i_;
    bool closed = false;
    for (;;) {
      const bool spaced = skip_space();
      if (i_ == text_.size()) break;
      const char c = text_[i_];
      if (closed) fail("unexpected " + quoted_token(text_, i_) + " after ']'", i_);
      if (c == ']') {
        if (!bracketed) fail("missing '[' for the ']'", i_);
        if (!parens_.empty()) fail("missing ')'", i_);
        end_list();
        closed = true;
        ++i_;
        continue;
      }
      if (c == '[') fail("unexpected '['", i_);
      if (c == ',' && parens_.empty()) {
        if (!in_element_) fail("missing value before ','", i_);
        finish_element();
        pending_comma_ = i_++;
        continue;
      }
      // MATLAB: white space between two operands separates elements, except in parentheses.
      if (in_element_ && spaced && parens_.empty() && last_ == Last::kOperand && starts_operand()) {
        finish_element();
      }
      if (!in_element_) start_element();
      read_token();
      current_.end = i_;
    }
    std::size_t end = text_.size();
    while (end > 0 && is_space(text_[end - 1])) --end;
    if (!parens_.empty()) fail("missing ')'", end);
    if (bracketed && !closed) fail("missing ']'", end);
    if (!closed) end_list();
    return std::move(elements_);
  }

 private:
  enum class Last { kStart, kOperand, kFunction, kOperator, kOpen, kComma };

  struct Paren {
    const Function* function = nullptr;  // null: plain parentheses
    std::size_t name = 0;                // offset of the function's name
    int commas = 0;
  };

  bool skip_space() {
    const std::size_t start = i_;
    while (i_ < text_.size() && is_space(text_[i_])) ++i_;
    return i_ != start;
  }

  bool starts_number(std::size_t i) const {
    return i < text_.size() &&
           (is_digit(text_[i]) || (text_[i] == '.' && i + 1 < text_.size() && is_digit(text_[i + 1])));
  }

  bool at_operand_start(std::size_t i) const {
    return starts_number(i) || (i < text_.size() && (is_name_start(text_[i]) || text_[i] == '('));
  }

  [[noreturn]] void fail_call_without_parenthesis() const {
    fail("missing '(' after " + quoted_token(text_, name_), name_);
  }

  /// Whether the token at i_ begins a new operand: a number, name or '(', or a sign directly
  /// before its operand ("-pi" does, "- pi" does not).
  bool starts_operand() const {
    if (at_operand_start(i_)) return true;
    return is_sign(text_[i_]) && (at_operand_start(i_ + 1) || (i_ + 1 < text_.size() && is_sign(text_[i_ + 1])));
  }

  void start_element() {
    in_element_ = true;
    pending_comma_ = kNone;
    current_ = Element{i_, i_, false};
    last_ = Last::kStart;
  }

  void finish_element() {
    const std::string_view source = text_.substr(current_.begin, current_.end - current_.begin);
    if (last_ == Last::kOperator) fail_incomplete(source, current_.begin);
    if (last_ == Last::kFunction) fail_call_without_parenthesis();
    elements_.push_back(current_);
    in_element_ = false;
  }

  void end_list() {
    if (in_element_) {
      finish_element();
    } else if (pending_comma_ != kNone) {
      fail("missing value after ','", pending_comma_);
    }
  }

  void read_token() {
    const std::size_t start = i_;
    const char c = text_[i_];
    if (last_ == Last::kFunction && c != '(') fail_call_without_parenthesis();
    if (starts_number(i_)) {
      read_number();
      return;
    }
    if (is_name_start(c)) {
      read_name();
      return;
    }
    switch (c) {
      case '+':
      case '-':
      case '*':
      case '/':
      case '^': last_ = Last::kOperator; break;
      case '(':
        parens_.push_back(last_ == Last::kFunction ? Paren{function_, name_, 0} : Paren{});
        last_ = Last::kOpen;
        break;
      case ')': close_paren(); break;
      case ',':  // inside parentheses: an argument separator
        if (parens_.back().function == nullptr) fail("unexpected ','", start);
        if (last_ == Last::kOpen || last_ == Last::kComma) fail("missing argument", start);
        ++parens_.back().commas;
        last_ = Last::kComma;
        break;
      default: fail("unexpected " + quoted_token(text_, start), start);
    }
    ++i_;
  }

  void read_number() {
    const std::size_t start = i_;
    while (i_ < text_.size() && is_digit(text_[i_])) ++i_;
    if (i_ < text_.size() && text_[i_] == '.') {
      ++i_;
      while (i_ < text_.size() && is_digit(text_[i_])) ++i_;
    }
    if (i_ < text_.size() && (text_[i_] == 'e' || text_[i_] == 'E')) {
      std::size_t j = i_ + 1;
      if (j < text_.size() && is_sign(text_[j])) ++j;
      if (j < text_.size() && is_digit(text_[j])) {
        while (j < text_.size() && is_digit(text_[j])) ++j;
        i_ = j;
      }
    }
    // "2pi", "1.2.3", "1e": MATLAB has no implicit product; say where the number stopped.
    if (i_ < text_.size() && (is_name_char(text_[i_]) || text_[i_] == '.')) {
      fail("unexpected " + quoted_token(text_, i_), i_);
    }
    const std::string_view literal = text_.substr(start, i_ - start);
    double value = 0.0;
    const auto [end, error] = std::from_chars(literal.data(), literal.data() + literal.size(), value);
    // from_chars reports underflow (1e-400, which is 0 as in MATLAB) like overflow.
    if (error == std::errc::result_out_of_range && std::isinf(std::strtod(std::string(literal).c_str(), nullptr))) {
      fail_not_finite(literal, start);
    }
    last_ = Last::kOperand;
  }

  void read_name() {
    const std::size_t start = i_;
    while (i_ < text_.size() && is_name_char(text_[i_])) ++i_;
    const std::string_view name = text_.substr(start, i_ - start);
    if (allow_time_ && name == kTime) {
      current_.uses_time = true;
      last_ = Last::kOperand;
    } else if (is_constant(name)) {
      last_ = Last::kOperand;
    } else if (const Function* f = find_function(name)) {
      function_ = f;
      name_ = start;
      last_ = Last::kFunction;
    } else {
      fail("unknown name " + quoted_text(name), start);
    }
  }

  void close_paren() {
    if (parens_.empty()) fail("missing '(' for the ')'", i_);
    const Paren paren = parens_.back();
    parens_.pop_back();
    if (paren.function == nullptr) {
      if (last_ == Last::kOpen) fail("unexpected ')'", i_);
    } else {
      if (last_ == Last::kComma) fail("missing argument", i_);
      const int arguments = last_ == Last::kOpen ? 0 : paren.commas + 1;
      if (arguments != paren.function->arity()) {
        fail("wrong number of arguments to " + quoted_text(paren.function->name) + " (expected " +
                 std::to_string(paren.function->arity()) + ", got " + std::to_string(arguments) + ")",
             paren.name);
      }
    }
    last_ = Last::kOperand;
  }

  std::string_view text_;
  bool allow_time_;
  std::size_t i_ = 0;
  std::vector<Element> elements_;
  std::vector<Paren> parens_;
  Element current_;
  bool in_element_ = false;
  std::size_t pending_comma_ = kNone;   // a top-level ',' not yet followed by a value
  Last last_ = Last::kStart;            // the last token of the current element
  const Function* function_ = nullptr;  // the last function name read, at offset name_
  std::size_t name_ = 0;
};

/// The element as muParser reads it, of the same length so that positions map back: power
/// spelled kPower, each run of unary signs folded into its last sign (muParser rejects "--2",
/// which MATLAB reads as 2), and a function name moved up to its '(' (muParser rejects
/// "sin (1)", which MATLAB accepts).
std::string muparser_text(std::string_view element) {
  std::string out(element);
  char before = '(';              // the last character that is not white space
  std::size_t last_sign = kNone;  // the last sign of the current run of unary signs
  std::size_t name = kNone;       // where the last token began, if it was a name
  std::size_t name_end = kNone;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const char c = out[i];
    if (is_space(c)) continue;
    if (is_name_start(c) && (i == 0 || (!is_name_char(out[i - 1]) && out[i - 1] != '.'))) {
      name = i;
      while (i + 1 < out.size() && is_name_char(out[i + 1])) ++i;
      name_end = i + 1;
      last_sign = kNone;
      before = out[i];
      continue;
    }
    if (c == '(' && name != kNone && name_end != i) {
      std::rotate(out.begin() + static_cast<std::ptrdiff_t>(name), out.begin() + static_cast<std::ptrdiff_t>(name_end),
                  out.begin() + static_cast<std::ptrdiff_t>(i));
    }
    name = kNone;
    const bool unary = is_sign(c) && std::string_view("+-*/^(,").find(before) != kNone;
    if (unary && last_sign != kNone) {
      out[i] = (out[last_sign] == '-') != (c == '-') ? '-' : '+';
      out[last_sign] = ' ';
    }
    last_sign = unary ? i : kNone;
    if (c == '^') out[i] = kPower;
    before = c;
  }
  return out;
}

std::string_view source_of(std::string_view text, const Element& element) {
  return text.substr(element.begin, element.end - element.begin);
}

/// Compiles the element into `parser` and evaluates it once; muParser's errors become
/// ValueErrors with the column in `text`.
double compile(mu::Parser& parser, std::string_view text, const Element& element) {
  const std::string_view source = source_of(text, element);
  if (source.size() > kMaxExpressionLength) {
    throw ValueError("expression at column " + column(element.begin) + " is too long: " +
                     std::to_string(source.size()) + " characters, at most " + std::to_string(kMaxExpressionLength));
  }
  try {
    parser.SetExpr(muparser_text(source));
    return parser.Eval();
  } catch (const mu::Parser::exception_type& error) {
    const int position = error.GetPos();
    const bool inside = position >= 0 && static_cast<std::size_t>(position) < source.size();
    switch (error.GetCode()) {
      case mu::ecUNEXPECTED_EOF: fail_incomplete(source, element.begin);
      case mu::ecUNEXPECTED_OPERATOR:
      case mu::ecUNASSIGNABLE_TOKEN:
      case mu::ecUNEXPECTED_ARG_SEP:
      case mu::ecUNEXPECTED_ARG:
      case mu::ecUNEXPECTED_VAL:
      case mu::ecUNEXPECTED_VAR:
      case mu::ecUNEXPECTED_PARENS:
      case mu::ecUNEXPECTED_FUN:
        if (inside) {
          // Snap to the start of a token: a name moved up to its '(' starts further right.
          std::size_t offset = element.begin + static_cast<std::size_t>(position);
          while (offset + 1 < element.end && is_space(text[offset])) ++offset;
          while (offset > element.begin && is_name_char(text[offset - 1]) && is_name_char(text[offset])) {
            --offset;
          }
          fail("unexpected " + quoted_token(text, offset), offset);
        }
        break;
      default: break;
    }
    throw ValueError("invalid expression at column " + column(element.begin) + ": " + quoted_text(source));
  }
}

/// A number alone ("1410", "-1.5e3"): read directly, which keeps a 1 MB line of numbers fast.
std::optional<double> plain_number(std::string_view source) {
  if (!source.empty() && source.front() == '+') source.remove_prefix(1);
  double value = 0.0;
  const auto [end, error] = std::from_chars(source.data(), source.data() + source.size(), value);
  if (error != std::errc() || end != source.data() + source.size()) return std::nullopt;
  return value;
}

/// The finite value of an element without t; `parser` is made on first need.
double evaluate_constant(std::optional<mu::Parser>& parser, std::string_view text, const Element& element) {
  const std::string_view source = source_of(text, element);
  std::optional<double> value = plain_number(source);
  if (!value) {
    if (!parser) configure(parser.emplace(), nullptr);
    value = compile(*parser, text, element);
  }
  if (!std::isfinite(*value)) fail_not_finite(source, element.begin);
  return *value;
}

void check_count(std::size_t got, std::size_t expected) {
  if (expected != 0 && got != expected) {
    throw ValueError("expected " + std::to_string(expected) + (expected == 1 ? " value" : " values") + ", got " +
                     std::to_string(got));
  }
}

/// Shortest text that reads back as x ("0.5", "0.001").
std::string format_number(double x) {
  std::array<char, 32> buffer{};
  const auto [end, error] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), x);
  return std::string(buffer.data(), end);
}

}  // namespace

double parse_scalar(std::string_view text) { return parse_vector(text, 1).front(); }

std::vector<double> parse_vector(std::string_view text, std::size_t expected) {
  const std::vector<Element> elements = Scanner(text, /*allow_time=*/false).run();
  check_count(elements.size(), expected);
  std::vector<double> values;
  values.reserve(elements.size());
  std::optional<mu::Parser> parser;
  for (const Element& element : elements) {
    values.push_back(evaluate_constant(parser, text, element));
  }
  return values;
}

Vector3 parse_vector3(std::string_view text) {
  const std::vector<double> v = parse_vector(text, 3);
  return Vector3(v[0], v[1], v[2]);
}

Vector6 parse_vector6(std::string_view text) {
  const std::vector<double> v = parse_vector(text, 6);
  return Eigen::Map<const Vector6>(v.data());
}

Pose parse_pose(std::string_view text) { return Pose(parse_vector6(text)); }

SliderHeights parse_heights(std::string_view text) { return SliderHeights(parse_vector6(text)); }

struct ForceProfile::Impl {
  struct Force {
    std::string text;
    double value = 0.0;                  // the value of a constant force
    std::unique_ptr<mu::Parser> parser;  // compiled, for a force in t
  };
  std::string text;
  double t = 0.0;  // muParser reads t from here, so Impl never moves (it lives behind impl_)
  std::vector<Force> forces;
  std::optional<std::string> non_finite;  // the first forces() met

  /// The values at t, non-finite ones included, and the index of the first of those (or -1).
  Vector6 values_at(double time, int& first_non_finite) {
    Vector6 values = Vector6::Zero();
    t = time;
    first_non_finite = -1;
    for (std::size_t i = 0; i < forces.size(); ++i) {
      const double value = forces[i].parser ? forces[i].parser->Eval() : forces[i].value;
      if (!std::isfinite(value) && first_non_finite < 0) first_non_finite = static_cast<int>(i);
      values[static_cast<Eigen::Index>(i)] = value;
    }
    return values;
  }
  std::string non_finite_text(double time, int i) const {
    return "force " + std::to_string(i + 1) + " is not finite at t = " + format_number(time) + ": " +
           quoted_text(forces[static_cast<std::size_t>(i)].text);
  }
};

ForceProfile ForceProfile::parse(std::string_view text, std::size_t expected) {
  if (expected == 0 || expected > static_cast<std::size_t>(Vector6::RowsAtCompileTime)) {
    throw std::invalid_argument("ForceProfile::parse: expected must be 1 to 6, got " + std::to_string(expected));
  }
  const std::vector<Element> elements = Scanner(text, /*allow_time=*/true).run();
  check_count(elements.size(), expected);
  auto impl = std::make_unique<Impl>();
  impl->text = std::string(text);
  impl->forces.reserve(elements.size());
  std::optional<mu::Parser> constants;
  for (const Element& element : elements) {
    Impl::Force force;
    force.text = std::string(source_of(text, element));
    if (element.uses_time) {
      force.parser = std::make_unique<mu::Parser>();
      configure(*force.parser, &impl->t);
      compile(*force.parser, text, element);  // its value at t = 0 is not needed
    } else {
      force.value = evaluate_constant(constants, text, element);
    }
    impl->forces.push_back(std::move(force));
  }
  return ForceProfile(std::move(impl));
}

ForceProfile::ForceProfile(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ForceProfile::ForceProfile(ForceProfile&&) noexcept = default;
ForceProfile& ForceProfile::operator=(ForceProfile&&) noexcept = default;
ForceProfile::~ForceProfile() = default;

std::size_t ForceProfile::size() const { return impl_->forces.size(); }

const std::string& ForceProfile::text() const { return impl_->text; }

Vector6 ForceProfile::evaluate(double t) const {
  int bad = -1;
  const Vector6 values = impl_->values_at(t, bad);
  if (bad >= 0) throw ValueError(impl_->non_finite_text(t, bad));
  return values;
}

Vector6 ForceProfile::forces(double t) {
  int bad = -1;
  const Vector6 values = impl_->values_at(t, bad);
  if (bad >= 0 && !impl_->non_finite) impl_->non_finite = impl_->non_finite_text(t, bad);
  return values;
}

const std::optional<std::string>& ForceProfile::non_finite_message() const { return impl_->non_finite; }

}  // namespace hexaglide::app
