#version 3.7;
global_settings { assumed_gamma 1 }
sphere { 0, 1 }
#debug concat(str(div(-7,2),0,0), " ", str(mod(-7,3),0,0), " ", str(int(-1.5),0,0), " ", str(ceil(1.2),0,0), str(floor(-1.2),0,0), str(abs(-3),0,0), "\n")
#debug concat(str(atan2(1,2),0,8), " ", str(pow(2,0.5),0,8), " ", str(degrees(1),0,6), " ", str(radians(180),0,6), " ", str(log(100),0,3), " ", str(ln(10),0,6), " ", str(exp(1),0,8), " ", str(sqrt(2),0,8), "\n")
#debug concat(str(sin(1),0,8), " ", str(cos(1),0,8), " ", str(tan(1),0,8), " ", str(asin(0.5),0,8), " ", str(acos(0.5),0,8), " ", str(atan(1),0,8), "\n")
#debug concat(str(sinh(1),0,8), " ", str(cosh(1),0,8), " ", str(tanh(1),0,8), " ", str(asinh(1),0,8), " ", str(acosh(2),0,8), " ", str(atanh(0.5),0,8), " ", str(pi,0,10), "\n")
#debug concat(str(select(-1,1,2,3),0,0), str(select(0,1,2,3),0/0), str(select(1,1,2,3),0,0), str(select(1,1,2),0,0), " ", str(max(1,5,3),0,0), str(min(4,2,8),0,0), " ", str(vlength(<3,4,0>),0,1), " ", str(vdot(x,y),0,0), " ", vstr(3,vcross(x,y),",",0,0), " ", v.str(3,vnormalize(<3,0,4>),",",0,2), "\n")
#debug concat(vstr(3,vrotate(x, <0,90,0>),",",0,4), " ", vstr(3,vaxis_rotate(x, y, 90),",",0,4), " ", vstr(3,vaxis_rotate(<1,2,3>, <1,1,0>, 33),",",0,5), "\n")
#debug concat(str(true,0,0), str(yes,0,0), str(on,0,0), str(false,0,0), str(no,0,0), str(off,0,0), " ", str(version,0,2), " ", str(clock,0,1), " ", str(image_width,0,0), "x", str(image_height,0,0), "\n")
#declare S = seed(42);
#debug concat(str(rand(S),0,8), " ", str(rand(S),0,8), " ", str(rand(S),0,8), "\n")
#declare S2 = seed(-7);
#debug concat(str(rand(S2),0,10), "\n")
