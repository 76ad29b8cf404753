// Tests: the tiling pattern, types 1 to 7 (square, hexagon, triangle, lozenge, rhombus, rectangle, octagon and square): each tile's value from 0 at its centre to its edge, each kind of tile in its own band, in the x-z plane, scaled, rotated and through a colour map with sharp steps.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 9, -7.5> look_at <0, 0, 0.3> right x*4/3 }
light_source { <0, 30, -30> color rgb 1 }
#declare M = color_map { [0 rgb <1,0,0>] [0.2 rgb <1,1,0>] [0.33 rgb <0,1,0>] [0.34 rgb <0,0.3,0.1>] [0.5 rgb <0,1,1>]
  [0.66 rgb <0,0,1>] [0.67 rgb <0.9,0.8,0.3>] [0.8 rgb <1,0,1>] [0.95 rgb 1] [0.95 rgb 0.2] }
#macro Tile(T, X, Z)
  box { <-1.45, -1, -1.45>, <1.45, 0, 1.45> translate <X, 0, Z>
    pigment { tiling T color_map { M } scale 0.8 rotate y*(T*13) translate <0.013, 0, 0.021> } }
#end
Tile(1, -4.5, 1.6)
Tile(2, -1.5, 1.6)
Tile(3, 1.5, 1.6)
Tile(4, 4.5, 1.6)
Tile(5, -3, -1.5)
Tile(6, 0, -1.5)
Tile(7, 3, -1.5)
