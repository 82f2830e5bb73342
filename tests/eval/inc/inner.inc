// inner.inc — used by include.test
#declare FromInner = 1;
