% a for loop ending at the largest integer stops there (the counter does not wrap around)
9223372036854775806 1 9223372036854775807 {=} for
% expect: 9223372036854775806
% expect: 9223372036854775807
