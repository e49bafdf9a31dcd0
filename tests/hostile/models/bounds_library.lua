-- the charged library functions still compute what Lua computes (values by hand)
local p = params { m = { 1, "kg" } }
local x = coord("x", "m")
kinetic(p.m * dot(x)^2 / 2)
local s = ("abc,def,ghi"):rep(100, ",")
local n = 0
for w in s:gmatch("[^,]+") do n = n + #w end
assert(n == 900, n)
assert(s:byte(1) == 97 and select("#", s:byte(1, 3)) == 3)
assert(("x_12"):match("^(%a+)_(%d+)$") == "x")
assert(s:sub(5, 7) == "def" and ("%5.2f"):format(3.14159) == " 3.14")
local t = {3, 1, 2}; table.sort(t); assert(table.concat(t, ",") == "1,2,3")
table.insert(t, 4); assert(table.remove(t, 1) == 1 and #t == 3)
assert(select("#", table.unpack(table.move({1, 2, 3}, 1, 3, 2))) == 4)
local ok, e = pcall(setmetatable, {}, { __gc = print }); assert(not ok)
assert(getmetatable(setmetatable({}, { __index = {} })) ~= nil)
assert(tonumber("ff", 16) == 255 and (string.gsub("a b c", "%s", "")) == "abc")
output("x", x, "m")
