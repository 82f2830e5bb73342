// scope_macro.inc — used by scope.test: a macro called here sees this file's #local
#local A = 546;
#macro ShowA() #debug concat(str(A,0,0), "\n") #end
ShowA()
