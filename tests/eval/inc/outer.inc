// outer.inc — used by include.test
#include "inner.inc"
#declare FromOuter = 2;
