# uavcov.idl TerrainGrid: topic /uavcov/terrain (world -> all, durable).
string mission_id
uint8 kind                 # as Mission.terrain_kind
uint32 columns             # along x
uint32 rows                # along y
float64 origin_x_m         # centre of cell (0, 0)
float64 origin_y_m
float64 cell_m
float32[] heights_m        # row-major, rows * columns values; empty for flat
