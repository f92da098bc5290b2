#include "nashgrid/equilibrium/nfg_io.h"

#include <cctype>
#include <cmath>
#include <limits>
#include <vector>

#include "nashgrid/core/atomic_file.h"
#include "nashgrid/core/error.h"
#include "nashgrid/core/text.h"

namespace nashgrid {

namespace {

struct Token {
  enum Kind { kWord, kString, kOpen, kClose, kComma, kEnd } kind;
  std::string text;
  std::size_t offset = 0;  // of its first byte: errors name its line and column
};

class Lexer {
 public:
  Lexer(std::string_view text, const std::string& file) : s_(text), file_(file) {}

  Token next() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
    const std::size_t start = pos_;
    if (pos_ >= s_.size()) return {Token::kEnd, "", start};
    const char c = s_[pos_];
    if (c == '{') return ++pos_, Token{Token::kOpen, "{", start};
    if (c == '}') return ++pos_, Token{Token::kClose, "}", start};
    if (c == ',') return ++pos_, Token{Token::kComma, ",", start};
    if (c == '"') {
      std::string out;
      ++pos_;
      while (true) {
        if (pos_ >= s_.size()) fail(start, "unterminated string");
        const char d = s_[pos_++];
        if (d == '\\' && pos_ < s_.size()) {
          out += s_[pos_++];
          continue;
        }
        if (d == '"') break;
        out += d;
      }
      return {Token::kString, out, start};
    }
    while (pos_ < s_.size() && !std::isspace(static_cast<unsigned char>(s_[pos_])) && s_[pos_] != '{' &&
           s_[pos_] != '}' && s_[pos_] != ',' && s_[pos_] != '"')
      ++pos_;
    return {Token::kWord, std::string(s_.substr(start, pos_ - start)), start};
  }

  std::size_t size() const { return s_.size(); }

  // Line and column (in characters) of the byte at `offset`.
  [[noreturn]] void fail(std::size_t offset, const std::string& what) const {
    const LineColumn lc = line_column(s_, offset);
    throw InputError(SourceLocation{file_, lc.line, lc.column, ""}, what);
  }

 private:
  std::string_view s_;
  const std::string& file_;
  std::size_t pos_ = 0;
};

// A word as quoted in a message: long ones (a million digits) cut, with their length.
std::string shortened(const std::string& w) {
  if (w.size() <= 40) return w;
  return w.substr(0, 30) + "... (" + std::to_string(w.size()) + " characters)";
}

std::string describe(const Token& t) {
  switch (t.kind) {
    case Token::kEnd:
      return "end of file";
    case Token::kString:
      return "string \"" + shortened(t.text) + "\"";
    default:
      return "'" + shortened(t.text) + "'";
  }
}

class Parser {
 public:
  Parser(std::string_view text, const std::string& file) : lex_(text, file) { advance(); }

  NormalFormGame<Rational> parse() {
    expect_word("NFG", "the header 'NFG 1 R' (or 'NFG 1 D')");
    expect_word("1", "version 1 after NFG");
    if (cur_.kind != Token::kWord || (cur_.text != "R" && cur_.text != "D"))
      fail("expected 'R' or 'D' after 'NFG 1', found " + describe(cur_));
    advance();
    std::string title;
    if (cur_.kind != Token::kString)
      fail("expected the game's title (a quoted string), found " + describe(cur_));
    title = cur_.text;
    advance();
    std::vector<std::string> players;
    expect(Token::kOpen, "'{' opening the list of player names");
    while (cur_.kind == Token::kString) players.push_back(cur_.text), advance();
    expect(Token::kClose, "a quoted player name or '}'");
    if (players.empty()) fail("the game has no players");
    expect(Token::kOpen, "'{' opening the numbers of strategies");
    std::vector<int> counts;
    std::vector<std::vector<std::string>> names;
    if (cur_.kind == Token::kOpen) {  // { { "a" "b" } { "c" "d" } }
      while (cur_.kind == Token::kOpen) {
        advance();
        names.emplace_back();
        while (cur_.kind == Token::kString) names.back().push_back(cur_.text), advance();
        expect(Token::kClose, "a quoted strategy name or '}'");
        if (names.back().empty()) fail("player " + std::to_string(names.size()) + " has no strategies");
        counts.push_back(static_cast<int>(names.back().size()));
      }
    } else {
      while (cur_.kind == Token::kWord) {
        const auto q = parse_rational(cur_.text);
        if (!q || q->get_den() != 1 || *q < 1 || *q > 1000000)
          fail("expected a positive number of strategies, found " + describe(cur_));
        counts.push_back(static_cast<int>(q->get_num().get_si()));
        advance();
      }
    }
    expect(Token::kClose, "'}' closing the strategies");
    if (counts.size() != players.size())
      fail(std::to_string(players.size()) + " players but strategies for " + std::to_string(counts.size()));
    std::size_t profiles = 1;
    for (int c : counts) {
      profiles *= static_cast<std::size_t>(c);
      if (profiles > 50'000'000) fail("the game is too large");
    }
    if (cur_.kind == Token::kString) advance();  // the optional comment
    // Every number still to come takes a character and a separator: a large game whose header
    // declares more than the rest of the file can hold is refused before it is allocated (a
    // 50-byte file declaring 50 million profiles took 20 s and gigabytes before its error).
    // Small ones are read on, to the exact place where the numbers end.
    const std::size_t numbers = cur_.kind == Token::kOpen ? profiles : profiles * counts.size();
    if (profiles * counts.size() > 100'000'000) fail("the game is too large");
    if (profiles * counts.size() > 1'000'000 && 2 * numbers - 1 > lex_.size() - cur_.offset)
      fail("the header declares " + std::to_string(profiles) + " profiles, which need " +
           std::to_string(numbers) + " numbers, but the file has " +
           std::to_string(lex_.size() - cur_.offset) + " more bytes");
    NormalFormGame<Rational> g(counts);
    g.title = title;
    g.player_names = players;
    if (!names.empty()) g.action_names = names;
    const int n = static_cast<int>(counts.size());
    if (cur_.kind == Token::kOpen) {  // outcome version
      advance();
      std::vector<std::vector<Rational>> outcomes;
      while (cur_.kind == Token::kOpen) {
        advance();
        if (cur_.kind == Token::kString) advance();  // outcome name
        std::vector<Rational> pay;
        for (int p = 0; p < n; ++p) {
          if (p > 0 && cur_.kind == Token::kComma) advance();
          pay.push_back(number("payoff " + std::to_string(p + 1) + " of outcome " +
                               std::to_string(outcomes.size() + 1)));
        }
        expect(Token::kClose, "'}' closing outcome " + std::to_string(outcomes.size() + 1) + " (it has " +
                                  std::to_string(n) + " payoffs)");
        outcomes.push_back(std::move(pay));
      }
      expect(Token::kClose, "'{' opening an outcome or '}' closing the outcomes");
      for (std::size_t t = 0; t < profiles; ++t) {
        const Rational k = number("the outcome number of profile " + std::to_string(t + 1));
        if (k.get_den() != 1 || k < 0 || k > static_cast<long>(outcomes.size()))
          fail("outcome number " + to_string(k) + " of profile " + std::to_string(t + 1) + " is not in 0.." +
                   std::to_string(outcomes.size()),
               prev_offset_);
        const std::size_t idx = ours(g, t);
        for (int p = 0; p < n; ++p)
          g.payoff(idx, p) = k == 0 ? Rational(0) : outcomes[k.get_num().get_ui() - 1][p];
      }
    } else {
      for (std::size_t t = 0; t < profiles; ++t) {
        const std::size_t idx = ours(g, t);
        for (int p = 0; p < n; ++p)
          g.payoff(idx, p) =
              number("payoff of player " + std::to_string(p + 1) + " at profile " + std::to_string(t + 1) +
                     " (" + std::to_string(profiles * n) + " payoffs expected)");
      }
    }
    if (cur_.kind != Token::kEnd) fail("unexpected " + describe(cur_) + " after the payoffs");
    return g;
  }

 private:
  // Gambit's profile number t (first player fastest) as our profile index.
  static std::size_t ours(const NormalFormGame<Rational>& g, std::size_t t) {
    std::vector<int> a(g.num_players());
    for (int p = 0; p < g.num_players(); ++p) {
      a[p] = static_cast<int>(t % static_cast<std::size_t>(g.num_actions(p)));
      t /= static_cast<std::size_t>(g.num_actions(p));
    }
    return g.profile_index(a);
  }
  void advance() {
    prev_offset_ = cur_.offset;
    cur_ = lex_.next();
  }
  [[noreturn]] void fail(const std::string& what) const { lex_.fail(cur_.offset, what); }
  [[noreturn]] void fail(const std::string& what, std::size_t offset) const { lex_.fail(offset, what); }
  void expect(Token::Kind k, const std::string& what) {
    if (cur_.kind != k) fail("expected " + what + ", found " + describe(cur_));
    advance();
  }
  void expect_word(const char* w, const std::string& what) {
    if (cur_.kind != Token::kWord || cur_.text != w) fail("expected " + what + ", found " + describe(cur_));
    advance();
  }
  Rational number(const std::string& what) {
    if (cur_.kind != Token::kWord) fail("expected " + what + ", found " + describe(cur_));
    const auto q = parse_rational(cur_.text);
    if (!q)
      fail("expected " + what + " as a finite number (integer, decimal or p/q), found '" +
           shortened(cur_.text) + "'");
    // Every method but the exact ones computes in doubles: a number beyond their range is
    // refused here, where its line is known.
    if (!std::isfinite(q->get_d()) || abs(*q) > Rational(std::numeric_limits<double>::max()))
      fail(what + ": the number '" + shortened(cur_.text) +
           "' is beyond the range of double (about 1.8e308)");
    advance();
    return *q;
  }

  Lexer lex_;
  Token cur_{Token::kEnd, "", 0};
  std::size_t prev_offset_ = 0;
};

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string header(const NormalFormGame<Rational>& g) {
  std::string s = "NFG 1 R " + quoted(g.title) + " {";
  for (int p = 0; p < g.num_players(); ++p)
    s += " " + quoted(p < static_cast<int>(g.player_names.size()) ? g.player_names[p]
                                                                  : "Player " + std::to_string(p + 1));
  s += " }\n";
  if (static_cast<int>(g.action_names.size()) == g.num_players()) {
    s += "{";
    for (int p = 0; p < g.num_players(); ++p) {
      s += " {";
      for (int a = 0; a < g.num_actions(p); ++a)
        s += " " + quoted(a < static_cast<int>(g.action_names[p].size()) ? g.action_names[p][a]
                                                                         : std::to_string(a + 1));
      s += " }";
    }
    s += " }\n";
  } else {
    s += "{";
    for (int p = 0; p < g.num_players(); ++p) s += " " + std::to_string(g.num_actions(p));
    s += " }\n";
  }
  return s + "\"\"\n\n";
}

// Our profile index of Gambit's profile t.
std::size_t our_index(const NormalFormGame<Rational>& g, std::size_t t) {
  std::vector<int> a(g.num_players());
  for (int p = 0; p < g.num_players(); ++p) {
    a[p] = static_cast<int>(t % static_cast<std::size_t>(g.num_actions(p)));
    t /= static_cast<std::size_t>(g.num_actions(p));
  }
  return g.profile_index(a);
}

}  // namespace

NormalFormGame<Rational> parse_nfg(std::string_view text, const std::string& file) {
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // a UTF-8 byte order mark
  return Parser(text, file).parse();
}

NormalFormGame<Rational> read_nfg(const std::string& path) { return parse_nfg(read_file(path), path); }

std::string to_nfg(const NormalFormGame<Rational>& g) {
  std::string s = header(g);
  for (std::size_t t = 0; t < g.num_profiles(); ++t) {
    const std::size_t k = our_index(g, t);
    for (int p = 0; p < g.num_players(); ++p) s += (t || p ? " " : "") + to_string(g.payoff(k, p));
  }
  return s + "\n";
}

std::string to_nfg_outcomes(const NormalFormGame<Rational>& g) {
  std::string s = header(g) + "{\n";
  for (std::size_t t = 0; t < g.num_profiles(); ++t) {
    const std::size_t k = our_index(g, t);
    s += "{ \"\"";
    for (int p = 0; p < g.num_players(); ++p) s += (p ? ", " : " ") + to_string(g.payoff(k, p));
    s += " }\n";
  }
  s += "}\n";
  for (std::size_t t = 0; t < g.num_profiles(); ++t) s += (t ? " " : "") + std::to_string(t + 1);
  return s + "\n";
}

NormalFormGame<Rational> to_rational(const NormalFormGame<double>& g) {
  NormalFormGame<Rational> q(g.num_actions());
  for (std::size_t k = 0; k < g.payoffs().size(); ++k) {
    if (!std::isfinite(g.payoffs()[k])) throw Error("to_rational: payoff is not finite");
    q.payoffs()[k] = rational_from_double(g.payoffs()[k]);
  }
  q.title = g.title;
  q.player_names = g.player_names;
  q.action_names = g.action_names;
  return q;
}

std::string to_nfg(const NormalFormGame<double>& game) { return to_nfg(to_rational(game)); }

NormalFormGame<double> to_double(const NormalFormGame<Rational>& g, const std::string& file) {
  NormalFormGame<double> d(g.num_actions());
  for (std::size_t k = 0; k < g.payoffs().size(); ++k) {
    const double v = g.payoffs()[k].get_d();
    if (!std::isfinite(v))
      throw InputError(
          SourceLocation{file, 0, 0, "payoffs"},
          "payoff " + to_string(g.payoffs()[k]).substr(0, 40) + " is outside the range of double");
    d.payoffs()[k] = v;
  }
  d.title = g.title;
  d.player_names = g.player_names;
  d.action_names = g.action_names;
  return d;
}

}  // namespace nashgrid
