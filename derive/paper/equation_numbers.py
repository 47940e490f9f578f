"""The paper's equation and figure numbers as TeX Live compiles its source (do not edit:
written by `python -m derive.paper.numbering --write`; tests/paper/test_numbering.py compiles
the source again and compares)."""

#: SHA-256 of the source the numbers were read from
SOURCE_SHA256 = 'b8f971270bd2316f565ad2cd14489ec6fab7eb13ef72164c91f208b8496effd9'

#: (line of the display's \begin, the row's index in it, the line the row starts on, the
#: paper's label in it or "", its number or 0 where amsmath numbers none): every row of
#: every display, in order
ROWS = (
    (67, 0, 68, 'eq:isoperimetric', 1),
    (91, 0, 92, 'eq:EnergyVMrescaled', 2),
    (113, 0, 114, '', 3),
    (118, 0, 119, '', 0),
    (118, 1, 123, '', 4),
    (130, 0, 131, '', 5),
    (134, 0, 135, 'eq:analyticalminimization', 6),
    (142, 0, 143, 'eq:Bulkmodulusmeanfield', 7),
    (157, 0, 158, '', 8),
    (166, 0, 167, '', 9),
    (170, 0, 171, 'eq:landauparameter', 10),
    (170, 1, 173, '', 11),
    (178, 0, 179, 'eq:criticalstrain', 12),
    (185, 0, 186, '', 13),
    (185, 1, 187, '', 14),
    (185, 2, 188, '', 15),
    (211, 0, 212, '', 0),
    (211, 1, 213, 'eq:curvedcriticalshape', 16),
    (231, 0, 232, '', 17),
    (240, 0, 241, '', 18),
    (253, 0, 254, '', 19),
    (260, 0, 261, '', 0),
    (260, 1, 262, '', 20),
    (269, 0, 270, 'eq:curvedarea', 21),
    (278, 0, 279, '', 0),
    (278, 1, 280, '', 22),
    (287, 0, 288, '', 23),
    (287, 1, 288, '', 0),
    (300, 0, 301, '', 24),
    (306, 0, 307, 'eq:pentagonshift', 25),
    (329, 0, 330, '', 26),
    (336, 0, 337, '', 27),
    (341, 0, 342, 'eq:diffconstraint', 28),
    (346, 0, 347, '', 29),
    (350, 0, 351, '', 30),
    (355, 0, 356, '', 31),
    (359, 0, 360, '', 32),
    (365, 0, 366, '', 33),
    (370, 0, 371, '', 34),
    (370, 1, 372, '', 35),
    (377, 0, 378, '', 36),
    (377, 1, 379, '', 37),
    (381, 0, 382, '', 38),
    (389, 0, 390, '', 0),
    (389, 1, 391, '', 39),
    (395, 0, 396, '', 0),
    (395, 1, 399, '', 40),
    (403, 0, 404, '', 41),
    (408, 0, 409, '', 42),
    (412, 0, 413, '', 43),
    (416, 0, 417, '', 44),
    (422, 0, 423, '', 45),
    (422, 1, 424, '', 46),
    (433, 0, 434, '', 0),
    (433, 1, 434, '', 47),
    (437, 0, 438, '', 48),
    (437, 1, 439, '', 49),
    (442, 0, 443, '', 50),
    (448, 0, 449, '', 51),
    (456, 0, 457, '', 52),
    (464, 0, 465, '', 53),
    (468, 0, 469, '', 54),
    (478, 0, 479, '', 55),
)

#: (line of the figure's \begin, the paper's label in it or "", its number)
FIGURES = (
    (104, 'fig:shearedhexagon', 1),
    (196, 'fig:', 2),
    (426, 'fig:', 3),
)

#: the equation counter's final value
EQUATIONS = 55

#: the census of the prose (derive.paper.census): sentences, those with a number, a comparison
#: or a claim, references to equations and figures
CENSUS = {'sentences': 247, 'checkable': 204, 'references': 20}
