local p = params { m = { 1, "kg" } }
local x = coord("x", "m")
kinetic(p.m * dot(x)^2 / 2)
local e = x
for i = 1, 25 do e = sin(e) * cos(e) + e end
output("e", e, "m")
