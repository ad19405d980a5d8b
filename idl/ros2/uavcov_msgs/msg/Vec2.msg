# uavcov.idl Vec2. Units are in the names of the fields that hold it.
float64 x
float64 y
