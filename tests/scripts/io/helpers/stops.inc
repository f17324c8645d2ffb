% stops.inc: prints a line and then fails, to show that an error inside run unwinds to stopped.
"in stops.inc" =
nosuch_name_in_inc
"never" =
