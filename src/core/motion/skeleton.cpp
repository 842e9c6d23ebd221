#include "core/motion/skeleton.h"

namespace mm {

bool isRotation(Channel c) { return c == Channel::kRx || c == Channel::kRy || c == Channel::kRz; }
bool isTranslation(Channel c) { return c == Channel::kTx || c == Channel::kTy || c == Channel::kTz; }

int channelAxis(Channel c) {
  switch (c) {
    case Channel::kTx:
    case Channel::kRx:
      return 0;
    case Channel::kTy:
    case Channel::kRy:
      return 1;
    case Channel::kTz:
    case Channel::kRz:
      return 2;
    case Channel::kL:
      return -1;
  }
  return -1;
}

std::string_view channelName(Channel c) {
  switch (c) {
    case Channel::kTx:
      return "tx";
    case Channel::kTy:
      return "ty";
    case Channel::kTz:
      return "tz";
    case Channel::kRx:
      return "rx";
    case Channel::kRy:
      return "ry";
    case Channel::kRz:
      return "rz";
    case Channel::kL:
      return "l";
  }
  return "?";
}

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    char x = a[i], y = b[i];
    if (x >= 'A' && x <= 'Z') x = static_cast<char>(x - 'A' + 'a');
    if (y >= 'A' && y <= 'Z') y = static_cast<char>(y - 'A' + 'a');
    if (x != y) return false;
  }
  return true;
}

int Skeleton::dofCount() const {
  int n = 0;
  for (const Joint& j : joints) n += static_cast<int>(j.channels.size());
  return n;
}

int Skeleton::findJoint(std::string_view n) const {
  for (size_t i = 0; i < joints.size(); ++i)
    if (iequals(joints[i].name, n)) return static_cast<int>(i);
  return -1;
}

std::vector<int> Skeleton::children(int joint) const {
  std::vector<int> out;
  for (size_t i = 0; i < joints.size(); ++i)
    if (joints[i].parent == joint) out.push_back(static_cast<int>(i));
  return out;
}

void Skeleton::assignDofIndices() {
  int n = 0;
  for (Joint& j : joints) {
    j.firstDof = n;
    n += static_cast<int>(j.channels.size());
  }
}

}  // namespace mm
