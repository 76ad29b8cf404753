// Tests: camera given only by location, direction, right, up and a tilted sky with look_at (rolled view).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera {
  location <0.2, 1.5, -5.6>
  direction z*1.6
  right x*1.5
  up y*1.1
  sky <0.3, 1, 0>
  look_at <0, 0.8, 0>
}
light_source { <-5, 7, -5> rgb 1 }
sphere { <0, 1, 0>, 1 pigment { rgb <0.8, 0.5, 0.2> } }
sphere { <1.7, 0.4, -0.3>, 0.4 pigment { rgb <0.2, 0.7, 0.5> } }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.3 } }
