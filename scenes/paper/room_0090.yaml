format: pipetool/scene-1
name: room_0090
cell: 0.1
room: [7.5, 6.6, 4.0]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.7, 0.7, 4.0]
- kind: column
  min: [0.0, 5.9, 0.0]
  max: [0.7, 6.6, 4.0]
- kind: column
  min: [6.8, 0.0, 0.0]
  max: [7.5, 0.7, 4.0]
- kind: column
  min: [6.8, 5.9, 0.0]
  max: [7.5, 6.6, 4.0]
- kind: column
  min: [3.2, 0.0, 0.0]
  max: [3.9, 0.7, 4.0]
- kind: column
  min: [3.2, 5.9, 0.0]
  max: [3.9, 6.6, 4.0]
- kind: beam
  min: [0.0, 0.0, 3.2]
  max: [7.5, 0.3, 4.0]
  role: main
- kind: beam
  min: [0.0, 6.3, 3.2]
  max: [7.5, 6.6, 4.0]
  role: main
- kind: beam
  min: [0.0, 0.0, 3.2]
  max: [0.3, 6.6, 4.0]
  role: main
- kind: beam
  min: [7.2, 0.0, 3.2]
  max: [7.5, 6.6, 4.0]
  role: main
- kind: beam
  min: [3.4, 0.0, 3.2]
  max: [3.7, 6.6, 4.0]
  role: main
- kind: beam
  min: [2.1, 0.0, 3.6]
  max: [2.3, 6.6, 4.0]
  role: secondary
- kind: beam
  min: [4.7, 0.0, 3.6]
  max: [4.9, 6.6, 4.0]
  role: secondary
pipes:
- id: p1
  start: [0.0, 5.05, 2.85]
  end: [5.75, 0.0, 1.45]
  diameter: 0.1
