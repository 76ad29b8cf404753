// Tests: density_file df3 densities (the installed include folder's spiral.df3, found as POV-Ray finds it): nearest sample (interpolate 0) and trilinear (interpolate 1) and tricubic (interpolate 2, with POV-Ray's wrapping of the index before the first), over the unit cube moved into place, with a colour_map.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.6, -3.2> look_at <0, 0, 0> right x*4/3 }
background { rgb <0.05, 0.05, 0.1> }
#macro Cloud(I)
  box { 0, 1 pigment { rgbt 1 } hollow
    interior { media { emission <1, 0.8, 0.6> * 3 absorption 1
      density { density_file df3 "spiral.df3" interpolate I
        color_map { [0 rgb 0] [0.3 rgb <0.2, 0.4, 1>] [1 rgb 1] } } } }
    translate -0.5 scale <1.1, 0.3, 1.1> rotate 25*x }
#end
object { Cloud(0) translate -0.65*x }
object { Cloud(2) translate <0, 0.5, 0.8> }
object { Cloud(1) translate 0.65*x }
