// bad.inc — used by errors.test
#declare Fine = 1;
#declare Broken = Fine + Missing;
