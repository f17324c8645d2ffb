% bedsize reads a printer's bed as three sizes in mm; anything else is refused.
"250x210x210" bedsize ==
"300.5x200x150" bedsize ==
"250x210" bedsize
% expect: [250.0 210.0 210.0]
% expect: [300.5 200.0 150.0]
% expect error: rangecheck in 'bedsize'
