% ln and log
1 ln == 2 ln == 10 ln == 0.5 ln == 100 ln == 2.718281828 ln ==
1 log == 10 log == 100 log == 1000 log == 2 log == 0.01 log == 1e-5 log ==
1 ln type == 10 log type ==
2 ln 3 ln add 6 ln sub abs 1e-5 lt =
1000000 log ==
