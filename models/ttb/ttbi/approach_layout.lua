-- The paper's system with rails that run on over the embankment (docs/bridges.md
-- "Approach track"): a layout for ttb.ttbi.system's assemble.
--
-- Per side s, one line of ttb.approach_track from x_a = -L_a to x_b = L + L_a
-- (rail, sleeper and ballast layers in n sine modes of the line, pinned at its
-- far ends), the ballast on the subgrade (k_g, c_g per rail seat, on the
-- ground) over the approaches and on the bridge over 0 <= x <= L (the
-- paper's k_f, c_f). The bridge is given by bridge(p), returning for each side
-- an object with :w(x) (the deflection of the deck under that rail line), the
-- number of its modes, x_w where its deflection is reported as midspan_*
-- (default L/2), and I_b when it is the paper's beam (then the DAF outputs
-- and Table 5 reports are made).
-- The train starts at rest in static equilibrium with its front wheelset at
-- x_0 (wheels beyond the line rest on rigid ground, which the line's pinned
-- far ends meet), runs at v, and the run ends when the rear wheelset is
-- 5 m past the bridge: x_1 = x_0 + v t, t_end = (L + 2 (l_b + l_w) + 5 - x_0) / v.
local approach = require "ttb.approach_track"

local layout = {}

-- The approach's parameters.
function layout.parameters()
  return params {
    L_a = { 30,      "m",     "approach track length before and after the bridge" },
    x_0 = { -8,      "m",     "front wheelset's position at t = 0 (the bridge's entry at 0)" },
    k_g = { 7.75e7,  "N/m",   "ballast-subgrade stiffness per rail seat on the embankment" },
    c_g = { 3.115e4, "N s/m", "ballast-subgrade damping per rail seat on the embankment" },
  }
end

-- layout.new(modes, bridge) -> a layout function of p (p: ttbi.parameters()
-- joined with layout.parameters()).
function layout.new(modes, bridge)
  return function(p)
    local under = bridge(p)
    local sides = {}
    for _, s in ipairs { 1, -1 } do
      local b = under[s]
      local line = approach.layered {
        name = s == 1 and "R" or "L", x_a = -p.L_a, x_b = p.L + p.L_a, modes = modes, l_s = p.l_s,
        rail = { EI = p.E_r * p.I_r, mu = p.mu_r, c = p.c_r },
        sleeper = { m = p.m_s }, ballast = { m = p.m_ba },
        rail_sleeper = { k = p.k_p, c = p.c_p },
        sleeper_ballast = { k = p.k_b, c = p.c_b },
        supports = {
          { from = -p.L_a, to = 0, k = p.k_g, c = p.c_g },
          { from = 0, to = p.L, k = p.k_f, c = p.c_f, under = b, modes = b.modes },
          { from = p.L, to = p.L + p.L_a, k = p.k_g, c = p.c_g },
        },
      }
      local x_w = b.x_w or p.L / 2
      sides[s] = { rail = line, I_b = b.I_b, midspan = function() return b:w(x_w) end }
    end
    return sides, p.x_0 + p.v * t, (p.L + 2 * (p.l_b + p.l_w) + 5 - p.x_0) / p.v
  end
end

return layout
