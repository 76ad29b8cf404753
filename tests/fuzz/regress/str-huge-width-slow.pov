#version 3.7;
global_settings { assumed_gamma 1 }
sphere { 0, 1 }
#declare C = rgb <.1,.2,.3> green .9;
#debug concat(vstr(5,C,",",0,3), " ", str(C.gray,0,5), " ", str(C.red,0,1), str(C.green,0,1), "\n"//,.3> green .9;
#debug concat(vstr(5,C,",",0,3), " ", str(C.gray,055555555555555555555555555555555555555555555555,5), " ", str(C.red,0,1), str(C.green,A,1), "\n"// Tests: and  1 }
ion 3.7;
globatargetl_settings { assumed_gamma 1.0 }
#ifndef (S) #declare S = 1;), "\n"// T #endest
s: a 