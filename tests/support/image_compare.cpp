#include "image_compare.h"
