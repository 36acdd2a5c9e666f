% Octave's errors on the expm, CARE and DARE cases of tests/data, in each family's measure
% (expm rel_err = ||E - E_ref||_F / ||E_ref||_F; care, dare fwd_rel_err = ||X - X_ref||_F /
% ||X_ref||_F), one line per case: "family case value", or "family case ERROR message" where
% Octave refuses. Run from the project root:
%   octave --no-gui -q scripts/octave_benchmark_figures.m > tests/data/octave_measured.txt
% tests/data/octave_measured.txt is its output with Octave 7.3.0 and control 3.4.0 (care, dare:
% SLICOT SB02OD), Debian packages installed by hand for this cross-check (not a dependency of the
% project). Placement has its own script, scripts/octave_place_gains.m.
pkg load control
function c = case_at(cases, i)
  if iscell(cases), c = cases{i}; else, c = cases(i); end
end
d = jsondecode(fileread('tests/data/expm_cases.json'));
for i = 1:numel(d.cases)
  c = case_at(d.cases, i);
  try
    printf("expm %s %.3g\n", c.name, norm(expm(c.A) - c.E, 'fro') / norm(c.E, 'fro'));
  catch err
    printf("expm %s ERROR %s\n", c.name, strrep(err.message, "\n", " "));
  end
end
for family = {'care', 'dare'}
  d = jsondecode(fileread(['tests/data/' family{1} '_cases.json']));
  for i = 1:numel(d.cases)
    c = case_at(d.cases, i);
    try
      if strcmp(family{1}, 'care'), X = care(c.A, c.B, c.Q, c.R); else, X = dare(c.A, c.B, c.Q, c.R); end
      printf("%s %s %.3g\n", family{1}, c.name, norm(X - c.X_ref, 'fro') / norm(c.X_ref, 'fro'));
    catch err
      printf("%s %s ERROR %s\n", family{1}, c.name, strrep(err.message, "\n", " "));
    end
  end
end
