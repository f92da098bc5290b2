# A Moving AI benchmark map and its .scen problems (both files beside this one): two robots
# cross a small room around a pillar, one passing the other. `nashgrid show` draws it.
name: room-movingai
description: Two robots cross a room around a pillar (Moving AI .map + .scen)
topology: {type: square, movingai: room.map}
robots: {movingai_scen: room.scen, count: 2}
