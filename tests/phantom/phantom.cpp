#include "tests/phantom/phantom.h"
