-- HSLM-A<TRAIN> as coupled vehicles over a simply supported span: the model of
-- `ttb check --vehicles coupled`, generated once per train with --arg TRAIN=j
-- (mathematics and outputs: models/ttb/en1991/hslm_coupled.lua, vehicle values:
-- docs/hslm.md).
local TRAIN = arg("TRAIN", 1, "HSLM-A train number 1-10")
if math.type(TRAIN) ~= "integer" or TRAIN < 1 or TRAIN > 10 then
  fail("argument TRAIN: an HSLM-A train number from 1 to 10")
end
require("ttb.en1991.hslm_coupled").model(TRAIN)
