#include "core/motion/detail/kernel.h"
