-- a bridge file that loops in C
table.move({}, 1, 1e15, 2)
