// Tests: the tiling pattern, types 8 to 15 (squares with triangles, hexagons with triangles, offset squares, squares with rectangles both ways, turned squares in 3 and 5 bands, squares of two sizes): each tile's value from its centre to its edge in its band, through a colour map with sharp steps, scaled and rotated.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 11, -8.5> look_at <0, 0, 0.2> right x*4/3 }
light_source { <0, 30, -30> color rgb 1 }
#declare M = color_map { [0 rgb <1,0,0>] [0.2 rgb <1,1,0>] [0.33 rgb <0,1,0>] [0.34 rgb <0,0.3,0.1>] [0.5 rgb <0,1,1>]
  [0.66 rgb <0,0,1>] [0.67 rgb <0.9,0.8,0.3>] [0.8 rgb <1,0,1>] [0.95 rgb 1] [0.95 rgb 0.2] }
#macro Tile(T, X, Z, S)
  box { <-1.2, -1, -1.2>, <1.2, 0, 1.2> translate <X, 0, Z>
    pigment { tiling T color_map { M } scale S rotate y*(T*13) translate <0.013, 0, 0.021> } }
#end
Tile(8, -3.9, 2.7, 0.45)
Tile(9, -1.3, 2.7, 0.45)
Tile(10, 1.3, 2.7, 0.45)
Tile(11, 3.9, 2.7, 0.45)
Tile(12, -3.9, .1, 0.45)
Tile(13, -1.3, .1, 0.45)
Tile(14, 1.3, .1, 0.45)
Tile(15, 3.9, .1, 0.35)
