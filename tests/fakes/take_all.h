// What the in-memory channels of the scheduler and worker-loop tests share: a take empties the
// queue of samples waiting, in arrival order, as a DDS take does.
#pragma once

#include <deque>
#include <vector>

namespace mcsp::testing {

template <class T>
std::vector<T> TakeAll(std::deque<T>* queue) {
  std::vector<T> out(queue->begin(), queue->end());
  queue->clear();
  return out;
}

}  // namespace mcsp::testing
