-- The building blocks every model sees without require.
--
--   spring(k, c, e)       V += 1/2 k e^2,  D += 1/2 c (de/dt)^2   (e: an elongation)
--   gravity(g, bodies)    V += g * sum m_i y_i over { {m_i, y_i}, ... } (y upward)
--   include(block)        adds a block's own energies (block.T, block.V, block.D)
--   require_parameter(x, what)   x must not depend on coordinates or time
--   require_nonnegative(x, what) ... and its default value must be >= 0
local prelude = {}

function prelude.require_parameter(x, what)
  if not is_parameter(x) then
    fail(what .. " must be a parameter expression, not depend on coordinates or time")
  end
end

function prelude.require_nonnegative(x, what)
  prelude.require_parameter(x, what)
  local v = value(x)
  if v ~= nil and v < 0 then
    local names = table.concat(parameters_in(x), ", ")
    fail(string.format("%s is negative (%g) at the defaults%s", what, v,
                       names ~= "" and " of " .. names or ""))
  end
end

function prelude.spring(k, c, e)
  prelude.require_nonnegative(k, "spring stiffness")
  prelude.require_nonnegative(c, "damping coefficient")
  potential(k * e ^ 2 / 2)
  if c ~= 0 then dissipation(c * dot(e) ^ 2 / 2) end
end

function prelude.gravity(g, bodies)
  for _, body in ipairs(bodies) do
    prelude.require_nonnegative(body[1], "mass")
    potential(g * body[1] * body[2])
  end
end

function prelude.include(block)
  if block.T then kinetic(block.T) end
  if block.V then potential(block.V) end
  if block.D then dissipation(block.D) end
end

return prelude
