// Recursive-descent compiler from expression text to postfix byte code, and its evaluator.
//
// Precedence, lowest first: c ? a : b (right-assoc), ||, &&, == !=, < <= > >=, + -, * /,
// unary - +, ^ (right-assoc; binds tighter than a unary minus on its left, so -2^2 = -4, and
// takes a unary operand on its right, so 2^-1 = 0.5). && and || evaluate both sides and the
// conditional evaluates both branches: evaluation is a straight run over the code with no
// jumps, and an unused branch that yields NaN is simply discarded.
//
// Constant folding happens while emitting: in postfix code the last op of a sub-expression is
// its root, so an operator whose operands are each a single constant is replaced by its value,
// computed by the same evaluator. A conditional with a constant condition keeps only the chosen
// branch. is_constant() and depends_on_time() describe the folded code, so a variable in a
// branch that can never be taken does not count.
#include "core/expr/Expression.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <utility>

#include "core/config/Config.hpp"

namespace fsci::core {

namespace {

enum Code : int {
  kConst,
  kX,
  kY,
  kZ,
  kT,
  kNeg,
  kAdd,
  kSub,
  kMul,
  kDiv,
  kPow,
  kLt,
  kLe,
  kGt,
  kGe,
  kEq,
  kNe,
  kAnd,
  kOr,
  kSelect,
  kSin,
  kCos,
  kTan,
  kAsin,
  kAcos,
  kAtan,
  kSinh,
  kCosh,
  kTanh,
  kExp,
  kLog,
  kLog10,
  kSqrt,
  kAbs,
  kFloor,
  kCeil,
  kAtan2,
  kMin,
  kMax,
};

// Operands each code pops (it always pushes one result).
int pops(int code) {
  if (code <= kT) return 0;
  if (code == kNeg || (code >= kSin && code <= kCeil)) return 1;
  if (code == kSelect) return 3;
  return 2;
}

struct Function {
  const char* name;
  int code;
  int min_args, max_args;  // max_args < 0: any number >= min_args (min, max)
};
constexpr Function kFunctions[] = {
    {"sin", kSin, 1, 1},     {"cos", kCos, 1, 1},   {"tan", kTan, 1, 1},
    {"asin", kAsin, 1, 1},   {"acos", kAcos, 1, 1}, {"atan", kAtan, 1, 1},
    {"atan2", kAtan2, 2, 2}, {"sinh", kSinh, 1, 1}, {"cosh", kCosh, 1, 1},
    {"tanh", kTanh, 1, 1},   {"exp", kExp, 1, 1},   {"log", kLog, 1, 1},
    {"log10", kLog10, 1, 1}, {"sqrt", kSqrt, 1, 1}, {"abs", kAbs, 1, 1},
    {"floor", kFloor, 1, 1}, {"ceil", kCeil, 1, 1}, {"min", kMin, 2, -1},
    {"max", kMax, 2, -1},    {"pow", kPow, 2, 2},
};

// Evaluation stack capacity; the compiler rejects code that would need more.
constexpr int kMaxStack = 64;

std::string format_number(double v) {
  char buf[40];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// Characters that look like operators or constants, with what to write instead.
constexpr std::pair<long, const char*> kLookAlikes[] = {
    {0x2212, "-"},  {0x2013, "-"},  {0x2014, "-"},  {0x00D7, "*"},  {0x00B7, "*"},   {0x22C5, "*"},
    {0x2217, "*"},  {0x00F7, "/"},  {0x2215, "/"},  {0x00B2, "^2"}, {0x00B3, "^3"},  {0x03C0, "pi"},
    {0x2264, "<="}, {0x2265, ">="}, {0x2260, "!="}, {0x00A0, " "},  {0x2009, " "},   {0x202F, " "},
    {0x2018, "'"},  {0x2019, "'"},  {0x201C, "\""}, {0x201D, "\""}, {0x221A, "sqrt"}};

std::string hex(unsigned long v, int digits) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "%0*lX", digits, v);
  return buf;
}

// Bytes of the UTF-8 sequence starting at i (0 if the lead byte is invalid or the sequence is
// cut short or malformed).
size_t utf8_length(const std::string& s, size_t i) {
  const auto b = static_cast<unsigned char>(s[i]);
  const size_t n = b < 0x80           ? 1
                   : (b >> 5) == 0x6  ? 2
                   : (b >> 4) == 0xE  ? 3
                   : (b >> 3) == 0x1E ? 4
                                      : 0;
  if (n == 0 || i + n > s.size()) return 0;
  for (size_t k = 1; k < n; ++k)
    if ((static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80) return 0;
  return n;
}

long utf8_code_point(const std::string& s, size_t i, size_t n) {
  const auto b = static_cast<unsigned char>(s[i]);
  long cp = n == 1 ? b : n == 2 ? (b & 0x1F) : n == 3 ? (b & 0x0F) : (b & 0x07);
  for (size_t k = 1; k < n; ++k) cp = (cp << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3F);
  return cp;
}

// Characters before byte `pos` (continuation bytes 10xxxxxx do not start one).
size_t character_index(const std::string& s, size_t pos) {
  size_t n = 0;
  for (size_t i = 0; i < pos && i < s.size(); ++i)
    if ((static_cast<unsigned char>(s[i]) & 0xC0) != 0x80) ++n;
  return n;
}

bool is_name_start(char c) {
  return std::isalpha(static_cast<unsigned char>(c)) || c == '_';
}
bool is_name_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

}  // namespace

class ExpressionCompiler {
 public:
  // The evaluator, shared by operator() and constant folding so both agree exactly.
  static double run(const Expression::Op* op, const Expression::Op* end, double x, double y,
                    double z, double t) {
    double s[kMaxStack];
    double* p = s;  // one past the top
    for (; op != end; ++op) {
      switch (op->code) {
        case kConst:
          *p++ = op->value;
          break;
        case kX:
          *p++ = x;
          break;
        case kY:
          *p++ = y;
          break;
        case kZ:
          *p++ = z;
          break;
        case kT:
          *p++ = t;
          break;
        case kNeg:
          p[-1] = -p[-1];
          break;
        case kAdd:
          --p, p[-1] += p[0];
          break;
        case kSub:
          --p, p[-1] -= p[0];
          break;
        case kMul:
          --p, p[-1] *= p[0];
          break;
        case kDiv:
          --p, p[-1] /= p[0];
          break;
        case kPow:
          --p, p[-1] = std::pow(p[-1], p[0]);
          break;
        case kLt:
          --p, p[-1] = p[-1] < p[0];
          break;
        case kLe:
          --p, p[-1] = p[-1] <= p[0];
          break;
        case kGt:
          --p, p[-1] = p[-1] > p[0];
          break;
        case kGe:
          --p, p[-1] = p[-1] >= p[0];
          break;
        case kEq:
          --p, p[-1] = p[-1] == p[0];
          break;
        case kNe:
          --p, p[-1] = p[-1] != p[0];
          break;
        case kAnd:
          --p, p[-1] = (p[-1] != 0.0) & (p[0] != 0.0);
          break;
        case kOr:
          --p, p[-1] = (p[-1] != 0.0) | (p[0] != 0.0);
          break;
        case kSelect:
          p -= 2, p[-1] = p[-1] != 0.0 ? p[0] : p[1];
          break;
        case kSin:
          p[-1] = std::sin(p[-1]);
          break;
        case kCos:
          p[-1] = std::cos(p[-1]);
          break;
        case kTan:
          p[-1] = std::tan(p[-1]);
          break;
        case kAsin:
          p[-1] = std::asin(p[-1]);
          break;
        case kAcos:
          p[-1] = std::acos(p[-1]);
          break;
        case kAtan:
          p[-1] = std::atan(p[-1]);
          break;
        case kSinh:
          p[-1] = std::sinh(p[-1]);
          break;
        case kCosh:
          p[-1] = std::cosh(p[-1]);
          break;
        case kTanh:
          p[-1] = std::tanh(p[-1]);
          break;
        case kExp:
          p[-1] = std::exp(p[-1]);
          break;
        case kLog:
          p[-1] = std::log(p[-1]);
          break;
        case kLog10:
          p[-1] = std::log10(p[-1]);
          break;
        case kSqrt:
          p[-1] = std::sqrt(p[-1]);
          break;
        case kAbs:
          p[-1] = std::abs(p[-1]);
          break;
        case kFloor:
          p[-1] = std::floor(p[-1]);
          break;
        case kCeil:
          p[-1] = std::ceil(p[-1]);
          break;
        case kAtan2:
          --p, p[-1] = std::atan2(p[-1], p[0]);
          break;
        case kMin:
          --p, p[-1] = p[0] < p[-1] ? p[0] : p[-1];
          break;
        case kMax:
          --p, p[-1] = p[0] > p[-1] ? p[0] : p[-1];
          break;
      }
    }
    return s[0];
  }

  ExpressionCompiler(const std::string& text, const std::map<std::string, double>& constants,
                     Expression& out)
      : text_(text), constants_(constants), out_(out) {}

  void compile() {
    for (const char* reserved : {"x", "y", "z", "t", "pi", "e"})
      if (constants_.count(reserved))
        throw ExpressionError(0, std::string("the constant name '") + reserved +
                                     "' is reserved (variables x, y, z, t; built-ins pi, e)");
    next();
    if (tok_ == Tok::end) fail(pos_, "empty expression; expected a number, a name or '('");
    parse_conditional(0);
    if (tok_ != Tok::end) {
      const bool operand = tok_ == Tok::number || tok_ == Tok::name || is("(");
      fail(pos_, "unexpected " + quoted_token() + " after a complete expression",
           operand ? "; expected an operator (write 2*x, not 2x)" : "; expected an operator");
    }
    finish();
  }

 private:
  enum class Tok { number, name, op, end };

  const std::string& text_;
  const std::map<std::string, double>& constants_;
  Expression& out_;
  std::vector<Expression::Op> code_;
  size_t pos_ = 0, end_ = 0;  // current token [pos_, end_)
  Tok tok_ = Tok::end;
  double number_ = 0;

  // --- errors ------------------------------------------------------------------------------

  // Positions in messages count characters (UTF-8 sequences count once), so they match what
  // the user sees; ExpressionError::position() is the same count.
  [[noreturn]] void fail(size_t pos, const std::string& what, const std::string& tail = "") const {
    const size_t at = character_index(text_, pos);
    throw ExpressionError(
        at, what + " at position " + std::to_string(at) + " in '" + text_ + "'" + tail);
  }

  // A byte >= 0x80 starts (or continues) a multi-byte UTF-8 character: name the whole
  // character, its code point, and the ASCII spelling of the usual look-alikes.
  [[noreturn]] void fail_non_ascii(size_t i) const {
    const size_t len = utf8_length(text_, i);
    const std::string ch = text_.substr(i, len);
    const long cp = len ? utf8_code_point(text_, i, len) : -1;
    if (cp < 0)
      fail(i,
           "unexpected byte 0x" + hex(static_cast<unsigned char>(text_[i]), 2) +
               " (not valid UTF-8 text)",
           "; expressions are written in ASCII");
    std::string hint = "; expressions are written in ASCII";
    for (const auto& [code, ascii] : kLookAlikes)
      if (code == cp) hint = std::string("; write '") + ascii + "' instead";
    fail(i, "unexpected character '" + ch + "' (U+" + hex(static_cast<unsigned long>(cp), 4) + ")",
         hint);
  }

  std::string token_text() const { return text_.substr(pos_, end_ - pos_); }
  std::string quoted_token() const {
    return tok_ == Tok::end ? std::string("end of expression") : "'" + token_text() + "'";
  }

  // --- lexer -------------------------------------------------------------------------------

  bool is(const char* op) const { return tok_ == Tok::op && token_text() == op; }

  bool accept(const char* op) {
    if (!is(op)) return false;
    next();
    return true;
  }

  void next() {
    size_t i = end_;
    while (i < text_.size() && std::isspace(static_cast<unsigned char>(text_[i]))) ++i;
    pos_ = i;
    if (i == text_.size()) {
      tok_ = Tok::end, end_ = i;
      return;
    }
    const char c = text_[i];
    const char d = i + 1 < text_.size() ? text_[i + 1] : '\0';
    if (std::isdigit(static_cast<unsigned char>(c)) ||
        (c == '.' && std::isdigit(static_cast<unsigned char>(d)))) {
      const auto r = std::from_chars(text_.data() + i, text_.data() + text_.size(), number_);
      end_ = static_cast<size_t>(r.ptr - text_.data());
      tok_ = Tok::number;
      if (r.ec != std::errc()) fail(pos_, "number '" + token_text() + "' is out of range");
      return;
    }
    if (is_name_start(c)) {
      end_ = i + 1;
      while (end_ < text_.size() && is_name_char(text_[end_])) ++end_;
      tok_ = Tok::name;
      return;
    }
    tok_ = Tok::op;
    const std::string two = text_.substr(i, 2);
    for (const char* op : {"<=", ">=", "==", "!=", "&&", "||"})
      if (two == op) {
        end_ = i + 2;
        return;
      }
    end_ = i + 1;
    if (std::string("+-*/^(),?:<>").find(c) != std::string::npos) return;
    if (c == '=') fail(i, "'=' is not an operator", "; use '==' to compare");
    if (c == '&') fail(i, "'&' is not an operator", "; use '&&'");
    if (c == '|') fail(i, "'|' is not an operator", "; use '||'");
    if (c == '!') fail(i, "'!' is not an operator", "; use '!=' to compare or 'c ? 0 : 1'");
    if (static_cast<unsigned char>(c) >= 0x80) fail_non_ascii(i);
    if (!std::isprint(static_cast<unsigned char>(c)))
      fail(i, "unexpected control character 0x" + hex(static_cast<unsigned char>(c), 2));
    fail(i, std::string("unexpected character '") + c + "'");
  }

  void expect(const char* op, size_t opened_at, const char* what) {
    if (accept(op)) return;
    fail(pos_, "expected '" + std::string(op) + "' " + what + " at position " +
                   std::to_string(opened_at) + ", found " + quoted_token());
  }

  // --- emission with folding ---------------------------------------------------------------

  bool all_constant(size_t from) const {
    for (size_t i = from; i < code_.size(); ++i)
      if (code_[i].code != kConst) return false;
    return true;
  }

  // Appends `code`; if its operands (the last pops(code) ops) are all constants, folds them.
  void emit(int code) {
    const size_t n = static_cast<size_t>(pops(code));
    if (code_.size() >= n && n > 0 && all_constant(code_.size() - n)) {
      code_.push_back({code, 0.0});
      const double v =
          run(code_.data() + code_.size() - n - 1, code_.data() + code_.size(), 0, 0, 0, 0);
      code_.resize(code_.size() - n - 1);
      code_.push_back({kConst, v});
      return;
    }
    code_.push_back({code, 0.0});
  }

  // --- grammar -----------------------------------------------------------------------------

  void guard(int depth) const {
    if (depth > 200) fail(pos_, "expression nested too deeply");
  }

  void parse_conditional(int depth) {
    guard(depth);
    const size_t cond = code_.size();
    parse_binary(0, depth);
    if (!is("?")) return;
    const size_t q = pos_;
    next();
    const size_t a = code_.size();
    parse_conditional(depth + 1);
    expect(":", q, "to complete the conditional 'c ? a : b' started by '?'");
    const size_t b = code_.size();
    parse_conditional(depth + 1);
    if (a == cond + 1 && code_[cond].code == kConst) {
      // Constant condition: keep the chosen branch only.
      if (code_[cond].value != 0.0)
        code_.erase(code_.begin() + static_cast<long>(b), code_.end());
      else
        code_.erase(code_.begin() + static_cast<long>(a), code_.begin() + static_cast<long>(b));
      code_.erase(code_.begin() + static_cast<long>(cond));
      return;
    }
    emit(kSelect);
  }

  // Binary levels from loosest (0) to tightest; each is left-associative.
  void parse_binary(int level, int depth) {
    struct Level {
      const char* ops[4];
      int codes[4];
    };
    static constexpr Level kLevels[] = {
        {{"||"}, {kOr}},
        {{"&&"}, {kAnd}},
        {{"==", "!="}, {kEq, kNe}},
        {{"<", "<=", ">", ">="}, {kLt, kLe, kGt, kGe}},
        {{"+", "-"}, {kAdd, kSub}},
        {{"*", "/"}, {kMul, kDiv}},
    };
    constexpr int kCount = static_cast<int>(std::size(kLevels));
    if (level == kCount) return parse_unary(depth);
    parse_binary(level + 1, depth);
    for (;;) {
      int code = -1;
      for (int k = 0; k < 4 && kLevels[level].ops[k]; ++k)
        if (is(kLevels[level].ops[k])) code = kLevels[level].codes[k];
      if (code < 0) return;
      next();
      parse_binary(level + 1, depth);
      emit(code);
    }
  }

  void parse_unary(int depth) {
    guard(depth);
    if (accept("-")) {
      parse_unary(depth + 1);
      emit(kNeg);
    } else if (accept("+")) {
      parse_unary(depth + 1);
    } else {
      parse_primary(depth);
      if (accept("^")) {
        parse_unary(depth + 1);
        emit(kPow);
      }
    }
  }

  std::string allowed_names() const {
    std::string s = "x, y, z, t, pi, e";
    for (const auto& [name, value] : constants_) s += ", " + name;
    return s;
  }

  std::vector<std::string> name_candidates() const {
    std::vector<std::string> c = {"x", "y", "z", "t", "pi", "e"};
    for (const auto& [name, value] : constants_) c.push_back(name);
    return c;
  }

  void parse_primary(int depth) {
    if (tok_ == Tok::number) {
      code_.push_back({kConst, number_});
      next();
      return;
    }
    if (tok_ == Tok::name) {
      const std::string name = token_text();
      const size_t at = pos_;
      next();
      if (is("(")) return parse_call(name, at, depth);
      if (name.size() == 1 && std::string("xyzt").find(name[0]) != std::string::npos) {
        code_.push_back({kX + static_cast<int>(std::string("xyzt").find(name[0])), 0.0});
        return;
      }
      if (auto it = constants_.find(name); it != constants_.end()) {
        code_.push_back({kConst, it->second});
      } else if (name == "pi") {
        code_.push_back({kConst, std::numbers::pi});
      } else if (name == "e") {
        code_.push_back({kConst, std::numbers::e});
      } else {
        for (const auto& f : kFunctions)
          if (name == f.name)
            fail(at, "function '" + name + "' needs its arguments in parentheses",
                 ", e.g. " + name + "(x)");
        const std::string hint = closest_match(name, name_candidates());
        fail(at, "unknown name '" + name + "'",
             (hint.empty() ? "" : "; did you mean '" + hint + "'?") +
                 "; allowed names: " + allowed_names());
      }
      return;
    }
    if (is("(")) {
      const size_t open = pos_;
      next();
      parse_conditional(depth + 1);
      expect(")", open, "to close the '(' opened");
      return;
    }
    fail(pos_, "expected a number, a name or '(', found " + quoted_token());
  }

  void parse_call(const std::string& name, size_t at, int depth) {
    const Function* fn = nullptr;
    for (const auto& f : kFunctions)
      if (name == f.name) fn = &f;
    if (!fn) {
      std::vector<std::string> names;
      std::string list;
      for (const auto& f : kFunctions) {
        names.push_back(f.name);
        list += (list.empty() ? "" : ", ") + std::string(f.name);
      }
      const std::string hint = closest_match(name, names);
      if (name.size() == 1 && std::string("xyzt").find(name[0]) != std::string::npos)
        fail(at, "'" + name + "' is a variable, not a function",
             "; write " + name + "*(...) to multiply");
      fail(at, "unknown function '" + name + "'",
           (hint.empty() ? "" : "; did you mean '" + hint + "'?") + "; functions: " + list);
    }
    const size_t open = pos_;
    next();  // '('
    int count = 0;
    if (!is(")")) {
      for (;;) {
        parse_conditional(depth + 1);
        ++count;
        // min/max fold pairwise into a chain, so any count >= 2 uses binary ops.
        if (fn->max_args < 0 && count >= 2) emit(fn->code);
        if (!accept(",")) break;
      }
    }
    if (!is(")"))
      fail(pos_, "expected ',' or ')' in the arguments of '" + name + "(' opened at position " +
                     std::to_string(open) + ", found " + quoted_token());
    next();
    const bool ok = count >= fn->min_args && (fn->max_args < 0 || count <= fn->max_args);
    if (!ok) {
      const std::string want = fn->max_args < 0 ? "at least " + std::to_string(fn->min_args)
                                                : std::to_string(fn->min_args);
      fail(at, "function '" + name + "' takes " + want +
                   (fn->min_args == 1 && fn->max_args == 1 ? " argument" : " arguments") +
                   ", got " + std::to_string(count));
    }
    if (fn->max_args >= 0) emit(fn->code);
  }

  void finish() {
    int depth = 0, max_depth = 0;
    bool constant = true, uses_t = false;
    for (const auto& op : code_) {
      depth += 1 - pops(op.code);
      max_depth = std::max(max_depth, depth);
      if (op.code >= kX && op.code <= kT) constant = false;
      if (op.code == kT) uses_t = true;
    }
    if (max_depth > kMaxStack)
      throw ExpressionError(0, "expression '" + text_ + "' is too complex (needs " +
                                   std::to_string(max_depth) + " stack slots, at most " +
                                   std::to_string(kMaxStack) + "); split it with constants");
    out_.code_ = std::move(code_);
    out_.constant_ = constant;
    out_.uses_t_ = uses_t;
    out_.max_stack_ = std::max(1, max_depth);
  }
};

Expression::Expression(double constant)
    : code_{{kConst, constant}}, text_(format_number(constant)) {}

Expression::Expression(const std::string& text, const std::map<std::string, double>& constants)
    : text_(text) {
  ExpressionCompiler(text_, constants, *this).compile();
  if (constant_ && !std::isfinite((*this)(0, 0, 0, 0)))
    throw ExpressionError(0, "expression '" + text_ + "' evaluates to " +
                                 format_number((*this)(0, 0, 0, 0)) +
                                 " everywhere (a division by zero, or log, sqrt, pow outside "
                                 "their domain)");
}

std::optional<std::array<double, 3>> Expression::first_non_finite(const std::vector<double>& xyz,
                                                                  double t) const {
  for (size_t i = 0; i + 2 < xyz.size(); i += 3)
    if (!std::isfinite((*this)(xyz[i], xyz[i + 1], xyz[i + 2], t)))
      return std::array<double, 3>{xyz[i], xyz[i + 1], xyz[i + 2]};
  return std::nullopt;
}

double Expression::operator()(double x, double y, double z, double t) const {
  if (constant_) return code_.empty() ? 0.0 : code_[0].value;
  return ExpressionCompiler::run(code_.data(), code_.data() + code_.size(), x, y, z, t);
}

}  // namespace fsci::core
