// scope_local.inc — used by scope.test
#local A = 2;
#local IncLocal = 1;
#declare IncGlobal = 3;
#debug concat("inside ", str(A,0,0), "\n")
