// A user's program: includes the umbrella header and uses the library.
#include <udil/udil.hpp>

#include <cstdio>

int main() {
  udil::Rng rng(7);
  const double u = rng.uniform();
  std::printf("udil consumer: uniform draw %.6f\n", u);
  return (u >= 0.0 && u < 1.0) ? 0 : 1;
}
