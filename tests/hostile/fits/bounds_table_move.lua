model "two_mass_chain"
table.move({}, 1, 1e15, 2)
