// counter.inc — used by include.test
#declare Count = Count + 1;
