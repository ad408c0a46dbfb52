% ppfxt_same_bits(a, b): 1 when a and b have the same size and the same IEEE bits everywhere.
function r = ppfxt_same_bits(a, b)
  r = isequal(size(a), size(b)) && all(typecast(a(:), 'uint64') == typecast(b(:), 'uint64'));
end
