# A POGEMA map file: letters a, b are the robots' starts, A, B their goals; both must use the
# one-cell passage in the middle row.
name: passage-pogema
description: Two robots swap sides through a one-cell passage (POGEMA map)
topology: {type: square, pogema: passage.pogema}
rules: {stay_action: true}
