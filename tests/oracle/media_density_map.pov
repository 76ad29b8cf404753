// Tests: a density_map: a gradient density whose entries are two declared densities (a constant and a spherical one) and an inline one (interior/media/media5.pov).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -5> look_at 0 right x*4/3 }
light_source { <3, 5, -4> rgb 1 }
background { rgb <0.1, 0.1, 0.2> }
#declare D1 = density { rgb <1, 0.5, 0.2> }
#declare D2 = density { spherical color_map { [0 rgb 0] [1 rgb <0.3, 0.6, 1>] } }
box { -1.5, 1.5 pigment { rgbt 1 } hollow
  interior { media { emission 1 absorption 0.5
    density { gradient x density_map { [0.2 D1] [0.5 D2] [0.8 bozo scale 0.3 color_map { [0 rgb 0] [1 rgb 1] }] } scale 3 translate -1.5*x } } }
  rotate <20, 30, 0> }
