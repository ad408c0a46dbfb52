#include "app/distribution.hpp"

namespace ppfxt::app {

namespace {
Distribution* g_distribution = nullptr;
}  // namespace

Distribution* distribution() { return g_distribution; }
void set_distribution(Distribution* d) { g_distribution = d; }

}  // namespace ppfxt::app
