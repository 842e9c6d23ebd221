#include "core/motion/skeleton.h"
#include "core/motion/detail/kernel.h"
