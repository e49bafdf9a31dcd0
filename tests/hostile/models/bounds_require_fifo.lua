local blk = require "blk.fifo"
