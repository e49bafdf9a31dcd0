-- a bridge file that never ends
while true do end
