#include "core/morph/morph_model.h"
#include "core/motion/skeleton.h"
