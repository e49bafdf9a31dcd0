-- The ten HSLM-A trains (ttb.en1991.hslm) as one list of axles selected by a
-- parameter, for a model that runs every train without regeneration
-- (models/hslm_bridge.lua over sine modes, models/hslm_fe_bridge.lua over
-- finite elements). With [train = j] = span(train, j - 1/2, j + 1/2), a
-- parameter-only factor computed once per parameter set, axle slot
-- k = 1 .. hslm.max_axles has the position behind the first axle and the force
--   x_k = sum_j [train = j] x_kj,   P_k = sum_j [train = j] P_j
-- (P_kj = 0 where HSLM-A<j> has fewer than k axles), and the train's length
-- (first to last axle) is sum_j [train = j] length_j.
local hslm = require "ttb.en1991.hslm"

local hslm_axles = {}

-- sum_j [train = j] values[j] for the parameter train.
local function of_train(train, values)
  local e = 0
  for j, value in ipairs(values) do e = e + span(train, j - 0.5, j + 0.5) * value end
  return e
end

-- The axles { x = x_k, P = P_k } (k = 1 .. hslm.max_axles) of the train the
-- parameter train selects.
function hslm_axles.axles(train)
  local positions = {}
  for j, tr in ipairs(hslm.trains) do positions[j] = hslm.positions(tr) end
  local axles = {}
  for k = 1, hslm.max_axles do
    local x, P = {}, {}
    for j, tr in ipairs(hslm.trains) do
      x[j] = positions[j][k] or 0
      P[j] = positions[j][k] and tr.P or 0
    end
    axles[k] = { x = of_train(train, x), P = of_train(train, P) }
  end
  return axles
end

-- The selected train's length, first to last axle [m].
function hslm_axles.length(train)
  local lengths = {}
  for j, tr in ipairs(hslm.trains) do lengths[j] = hslm.length(tr) end
  return of_train(train, lengths)
end

return hslm_axles
