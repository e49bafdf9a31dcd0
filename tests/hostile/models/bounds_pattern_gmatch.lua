local p = params { m = { 1, "kg" } }
local x = coord("x", "m")
kinetic(p.m * dot(x)^2 / 2)
local n = 0
for _ in string.gmatch(string.rep("a", 200), "(a-)(a-)(a-)(a-)(a-)(a-)b") do n = n + 1 end
