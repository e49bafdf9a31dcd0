-- A missing closing brace: Lua's parser reports the line.
local p = params {
  m = { 1, "kg", "mass" },

local x = coord("x", "m")
