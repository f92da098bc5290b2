#include "nashgrid/scenario/expression.h"

#include <gtest/gtest.h>

namespace nashgrid {
namespace {

Rational eval(const std::string& text, std::map<std::string, Rational> names = {}) {
  return evaluate_expression(text, names, {"f.yaml", 3, 10, "x"});
}

TEST(Expression, ExactArithmetic) {
  EXPECT_EQ(eval("1/3"), Rational(1, 3));
  EXPECT_EQ(eval("0.99"), Rational(99, 100));
  EXPECT_EQ(eval("1 - 2*p", {{"p", Rational(1, 3)}}), Rational(1, 3));
  EXPECT_EQ(eval("(1 - q) / 2", {{"q", Rational(1, 2)}}), Rational(1, 4));
  EXPECT_EQ(eval("-3 + -(-2)"), -1);
  EXPECT_EQ(eval("2 * 3 / 4"), Rational(3, 2));  // left to right
  EXPECT_EQ(eval("1/3 + 1/6"), Rational(1, 2));  // precedence: (1/3) + (1/6)
  EXPECT_EQ(eval("1 - 2 - 3"), -4);              // left associative
  EXPECT_EQ(eval("2.5e-1"), Rational(1, 4));
  EXPECT_EQ(eval("  7 "), 7);
}

void expect_error(const std::string& text, int column, const std::string& words) {
  try {
    eval(text, {{"p", 1}});
    FAIL() << "no error for " << text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "f.yaml");
    EXPECT_EQ(e.where().line, 3);
    EXPECT_EQ(e.where().column, column) << text << ": " << e.what();
    EXPECT_EQ(e.where().field, "x");
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(Expression, ErrorsPointAtTheCharacter) {
  expect_error("", 10, "empty");
  expect_error("1 +", 13, "ends");
  expect_error("1 + r", 14, "unknown parameter 'r'");
  expect_error("(1 + p", 16, "missing ')'");
  expect_error("1 / (p - 1)", 14, "division by zero");
  expect_error("1 $ 2", 12, "unexpected '$'");
  expect_error("1..2", 10, "bad number");
  expect_error("2 3", 12, "unexpected '3'");
}

// 30,000 nested parentheses or signs used to overflow the stack (SIGSEGV): now a one-line
// error at the first character beyond the limit, quoting only the text around it.
TEST(Expression, NestingDepthIsLimited) {
  const int deep = 30000;
  expect_error(std::string(deep, '(') + "1/4" + std::string(deep, ')'), 10 + kMaxExpressionDepth,
               "nested deeper than");
  expect_error(std::string(deep, '-') + "1", 10 + kMaxExpressionDepth, "nested deeper than");
  try {
    eval(std::string(deep, '(') + "1" + std::string(deep, ')'));
  } catch (const InputError& e) {
    EXPECT_LT(std::string(e.what()).size(), 200u);
  }
  // At the limit it still evaluates.
  const int ok = kMaxExpressionDepth;
  EXPECT_EQ(eval(std::string(ok, '(') + "1/4" + std::string(ok, ')')), Rational(1, 4));
  EXPECT_EQ(eval(std::string(ok, '-') + "1"), 1);
}

}  // namespace
}  // namespace nashgrid
