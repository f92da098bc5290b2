// Solves matching pennies with the installed equilibrium library: each player mixes 1/2, 1/2.
#include <nashgrid/equilibrium.h>

#include <iostream>

int main() {
  nashgrid::Bimatrix<double> g(2, 2);
  g.A(0, 0) = 1, g.A(0, 1) = -1, g.A(1, 0) = -1, g.A(1, 1) = 1;
  g.B(0, 0) = -1, g.B(0, 1) = 1, g.B(1, 0) = 1, g.B(1, 1) = -1;
  auto eq = nashgrid::lemke_howson(g, 0);
  std::cout << eq.strategies[0][0] << " " << eq.strategies[1][0] << "\n";
  auto near = [](double x) { return x > 0.5 - 1e-12 && x < 0.5 + 1e-12; };
  return near(eq.strategies[0][0]) && near(eq.strategies[1][0]) ? 0 : 1;
}
