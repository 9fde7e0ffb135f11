// Must not compile: MIEstimator supports float and double only.
#include <udil/stats/mi_estimator.hpp>

int main() {
  udil::MIEstimator<int> estimator(3);
  return estimator.k();
}
