// The plain path product (see pathproduct.h).
#include "app/oracle/pathproduct.h"

#include <stdexcept>
#include <string>

RigTForm pathProductRbt(const SgPath& path, int offsetFromEnd) {
  const int last = static_cast<int>(path.size()) - 1 - offsetFromEnd;
  if (offsetFromEnd < 0 || last < 0)
    throw std::invalid_argument("pathProductRbt: offset " + std::to_string(offsetFromEnd) + " is outside a path of " +
                                std::to_string(path.size()) + " nodes");
  RigTForm result;
  for (int i = 1; i <= last; ++i) result = result * path[static_cast<size_t>(i)]->getRbt();
  return result;
}
