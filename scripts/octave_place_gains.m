% Writes Octave's place gains for every case of tests/data/place_cases.json, one line per case:
% name rows cols K(1,:) K(2,:) ... (17 digits). Run from the project root:
%   octave --no-gui -q scripts/octave_place_gains.m > tests/data/octave_place_gains.txt
% tests/data/octave_place_gains.txt is its output with Octave 7.3.0 and control 3.4.0 (place:
% SLICOT SB01BD, Varga's Schur method), Debian packages installed by hand for this cross-check (not a
% dependency of the project).
pkg load control
d = jsondecode(fileread('tests/data/place_cases.json'));
for i = 1:numel(d.cases)
  if iscell(d.cases), c = d.cases{i}; else, c = d.cases(i); end
  p = c.poles(:, 1) + 1i * c.poles(:, 2);
  try
    K = place(c.A, c.B, p);
    printf("%s %d %d", c.name, rows(K), columns(K)); printf(" %.17g", K'); printf("\n");
  catch err
    printf("%s ERROR %s\n", c.name, strrep(err.message, "\n", " "));
  end
end
