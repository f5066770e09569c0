// The max-flow library's error hook. Without one, the Boykov-Kolmogorov library calls exit(1)
// when it runs out of memory -- in ParaView that ends the whole session. With this hook it
// throws std::bad_alloc instead, which the stage reports as its error.
#pragma once

#include <new>

namespace polycube
{

/// Pass as the error function of every maxflow::Graph.
[[noreturn]] inline void ThrowMaxFlowError(const char*)
{
  throw std::bad_alloc();
}

} // namespace polycube
