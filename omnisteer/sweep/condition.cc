#include "omnisteer/sweep/condition.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <string>
#include <string_view>

#include "omnisteer/core/diagnostics.h"
#include "omnisteer/sweep/variant_run.h"

namespace omnisteer::sweep {

enum class Op { kGreater, kGreaterEqual, kLess, kLessEqual, kEqual, kNotEqual };

struct Condition::Node {
  enum class Kind { kAnd, kOr, kCompare } kind = Kind::kCompare;
  std::shared_ptr<const Node> left, right;
  std::string field;
  Op op = Op::kEqual;
  bool is_number = false;
  double number = 0.0;
  std::string text;
};

namespace {

using NodePtr = std::shared_ptr<const Condition::Node>;

// the deepest nesting of parentheses a condition may have
constexpr int kMaxNesting = 100;

struct Token {
  enum class Kind { kWord, kString, kOp, kOpen, kClose, kEnd } kind = Kind::kEnd;
  std::string text;
  std::size_t pos = 0;
};

bool WordChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '.' || c == '-' ||
         c == '+';
}

class Parser {
 public:
  Parser(const std::string& text, const std::set<std::string>& fields,
         const std::set<std::string>& string_fields, std::vector<std::string>* names)
      : text_(text), fields_(fields), string_fields_(string_fields), names_(names) {
    Tokenise();
  }

  NodePtr Parse() {
    NodePtr n = Or();
    if (Peek().kind != Token::Kind::kEnd) Fail(Peek(), "'and', 'or' or the end");
    return n;
  }

 private:
  [[noreturn]] void Fail(const Token& at, const std::string& expected) const {
    const std::string found = at.kind == Token::Kind::kEnd ? "the end" : "'" + at.text + "'";
    throw InputError("--until", "in \"" + text_ + "\" at character " + std::to_string(at.pos + 1) +
                                    ": found " + found + ", expected " + expected);
  }

  void Tokenise() {
    std::size_t i = 0;
    while (i < text_.size()) {
      const char c = text_[i];
      if (std::isspace(static_cast<unsigned char>(c)) != 0) {
        ++i;
      } else if (c == '(' || c == ')') {
        tokens_.push_back({c == '(' ? Token::Kind::kOpen : Token::Kind::kClose, std::string(1, c), i});
        ++i;
      } else if (c == '>' || c == '<' || c == '=' || c == '!') {
        std::size_t j = i + 1;
        if (j < text_.size() && text_[j] == '=') ++j;
        const std::string op = text_.substr(i, j - i);
        if (op == "=" || op == "!") {
          throw InputError("--until", "in \"" + text_ + "\" at character " + std::to_string(i + 1) +
                                          ": found '" + op + "', expected one of > >= < <= == !=");
        }
        tokens_.push_back({Token::Kind::kOp, op, i});
        i = j;
      } else if (c == '"' || c == '\'') {
        const std::size_t close = text_.find(c, i + 1);
        if (close == std::string::npos) {
          throw InputError("--until", "in \"" + text_ + "\" at character " + std::to_string(i + 1) +
                                          ": the quoted text is not closed");
        }
        tokens_.push_back({Token::Kind::kString, text_.substr(i + 1, close - i - 1), i});
        i = close + 1;
      } else if (WordChar(c)) {
        std::size_t j = i;
        while (j < text_.size() && WordChar(text_[j])) ++j;
        tokens_.push_back({Token::Kind::kWord, text_.substr(i, j - i), i});
        i = j;
      } else {
        throw InputError("--until", "in \"" + text_ + "\" at character " + std::to_string(i + 1) +
                                        ": unexpected character '" + std::string(1, c) + "'");
      }
    }
    tokens_.push_back({Token::Kind::kEnd, "", text_.size()});
  }

  const Token& Peek() const { return tokens_[at_]; }
  const Token& Take() { return tokens_[at_ < tokens_.size() - 1 ? at_++ : at_]; }
  bool IsWord(const char* w) const { return Peek().kind == Token::Kind::kWord && Peek().text == w; }

  NodePtr Or() {
    NodePtr left = And();
    while (IsWord("or")) {
      Take();
      auto n = std::make_shared<Condition::Node>();
      n->kind = Condition::Node::Kind::kOr;
      n->left = left;
      n->right = And();
      left = n;
    }
    return left;
  }

  NodePtr And() {
    NodePtr left = Comparison();
    while (IsWord("and")) {
      Take();
      auto n = std::make_shared<Condition::Node>();
      n->kind = Condition::Node::Kind::kAnd;
      n->left = left;
      n->right = Comparison();
      left = n;
    }
    return left;
  }

  NodePtr Comparison() {
    if (Peek().kind == Token::Kind::kOpen) {
      // each level is a recursion of the parser: a bound instead of the end of the stack
      if (depth_ == kMaxNesting) {
        throw InputError("--until",
                         "in \"" + text_ + "\" at character " + std::to_string(Peek().pos + 1) +
                             ": found parentheses nested " + std::to_string(kMaxNesting + 1) +
                             " deep, expected at most " + std::to_string(kMaxNesting));
      }
      Take();
      ++depth_;
      NodePtr n = Or();
      --depth_;
      if (Peek().kind != Token::Kind::kClose) Fail(Peek(), "')'");
      Take();
      return n;
    }
    const Token field = Take();
    if (field.kind != Token::Kind::kWord || field.text == "and" || field.text == "or") {
      Fail(field, "a field name or '('");
    }
    if (!fields_.empty() && fields_.count(field.text) == 0) {
      std::string list;
      for (const std::string& f : fields_) list += (list.empty() ? "" : ", ") + f;
      throw InputError("--until", "in \"" + text_ + "\": unknown field '" + field.text +
                                      "'; expected one of: " + list);
    }
    const Token op = Take();
    if (op.kind != Token::Kind::kOp) Fail(op, "one of > >= < <= == !=");
    const Token value = Take();
    if (value.kind != Token::Kind::kWord && value.kind != Token::Kind::kString) {
      Fail(value, "a number or a word");
    }
    auto n = std::make_shared<Condition::Node>();
    n->field = field.text;
    n->op = op.text == ">"    ? Op::kGreater
            : op.text == ">=" ? Op::kGreaterEqual
            : op.text == "<"  ? Op::kLess
            : op.text == "<=" ? Op::kLessEqual
            : op.text == "==" ? Op::kEqual
                              : Op::kNotEqual;
    n->text = value.text;
    if (value.kind == Token::Kind::kWord) {
      const char* b = value.text.data();
      const char* e = b + value.text.size();
      if (b != e && *b == '+') ++b;
      double v = 0.0;
      auto [ptr, ec] = std::from_chars(b, e, v);
      n->is_number = ec == std::errc() && ptr == e && std::isfinite(v);
      n->number = v;
    }
    const bool string_field = string_fields_.count(field.text) > 0;
    if (string_field && n->op != Op::kEqual && n->op != Op::kNotEqual) {
      Fail(op, "== or != (" + field.text + " is text)");
    }
    if (!fields_.empty() && !string_field && !n->is_number) {
      Fail(value, "a number (" + field.text + " is a number)");
    }
    if (string_field) n->is_number = false;
    // a status is one of the words a run record has: "status != pased" would fail every run
    if (field.text == "status" &&
        std::find(kRunStatuses.begin(), kRunStatuses.end(), value.text) == kRunStatuses.end()) {
      std::string list;
      for (std::string_view s : kRunStatuses) list += (list.empty() ? "" : ", ") + std::string(s);
      Fail(value, "a status: one of " + list);
    }
    if (std::find(names_->begin(), names_->end(), field.text) == names_->end()) {
      names_->push_back(field.text);
    }
    return n;
  }

  const std::string& text_;
  const std::set<std::string>& fields_;
  const std::set<std::string>& string_fields_;
  std::vector<std::string>* names_;
  std::vector<Token> tokens_;
  std::size_t at_ = 0;
  int depth_ = 0;  // parentheses open at the current token
};

bool Compare(double a, Op op, double b) {
  switch (op) {
    case Op::kGreater:
      return a > b;
    case Op::kGreaterEqual:
      return a >= b;
    case Op::kLess:
      return a < b;
    case Op::kLessEqual:
      return a <= b;
    case Op::kEqual:
      return a == b;
    case Op::kNotEqual:
      return a != b;
  }
  return false;
}

bool Eval(const Condition::Node& n, const nlohmann::json& fields) {
  using Kind = Condition::Node::Kind;
  if (n.kind == Kind::kAnd) return Eval(*n.left, fields) && Eval(*n.right, fields);
  if (n.kind == Kind::kOr) return Eval(*n.left, fields) || Eval(*n.right, fields);
  if (!fields.contains(n.field)) return true;
  const nlohmann::json& v = fields.at(n.field);
  if (v.is_null()) return true;
  if (v.is_number() && n.is_number) return Compare(v.get<double>(), n.op, n.number);
  std::string s;
  if (v.is_string()) {
    s = v.get<std::string>();
  } else if (v.is_boolean()) {
    s = v.get<bool>() ? "true" : "false";
  } else if (v.is_number()) {
    return true;  // a number against a word: cannot be judged
  } else {
    s = v.dump();
  }
  // text: only == and != (checked at parse time when the field types are known)
  if (n.op == Op::kEqual) return s == n.text;
  if (n.op == Op::kNotEqual) return s != n.text;
  return Compare(static_cast<double>(s.compare(n.text)), n.op, 0.0);
}

}  // namespace

Condition Condition::Parse(const std::string& text, const std::set<std::string>& fields,
                           const std::set<std::string>& string_fields) {
  Condition c;
  c.text_ = text;
  Parser parser(text, fields, string_fields, &c.names_);
  c.root_ = parser.Parse();
  return c;
}

bool Condition::Evaluate(const nlohmann::json& fields) const { return Eval(*root_, fields); }

}  // namespace omnisteer::sweep
