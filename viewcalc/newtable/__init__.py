"""Next year's class table, ``viewcalc table new`` (issue 11): :mod:`.rules` (what makes a row a
good exercise), :mod:`.generate` (rows drawn from a seed), :mod:`.names` (who is in the class),
:mod:`.command` (options in, a verified table out)."""
