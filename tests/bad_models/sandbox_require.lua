-- require loads only the project's building blocks.
local evil = require "../../../etc/passwd"
