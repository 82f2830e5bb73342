// include_me.inc — found only through +L / -I / Library_Path
#declare IncColor = rgb <0, 1, 0>;
