format: pipetool/scene-1
name: room_0031
cell: 0.1
room: [7.5, 7.0, 3.6]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.6, 0.6, 3.6]
- kind: column
  min: [0.0, 6.4, 0.0]
  max: [0.6, 7.0, 3.6]
- kind: column
  min: [6.9, 0.0, 0.0]
  max: [7.5, 0.6, 3.6]
- kind: column
  min: [6.9, 6.4, 0.0]
  max: [7.5, 7.0, 3.6]
- kind: column
  min: [3.9, 0.0, 0.0]
  max: [4.5, 0.6, 3.6]
- kind: column
  min: [3.9, 6.4, 0.0]
  max: [4.5, 7.0, 3.6]
- kind: beam
  min: [0.0, 0.0, 2.8]
  max: [7.5, 0.4, 3.6]
  role: main
- kind: beam
  min: [0.0, 6.6, 2.8]
  max: [7.5, 7.0, 3.6]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.8]
  max: [0.4, 7.0, 3.6]
  role: main
- kind: beam
  min: [7.1, 0.0, 2.8]
  max: [7.5, 7.0, 3.6]
  role: main
- kind: beam
  min: [4.0, 0.0, 2.8]
  max: [4.4, 7.0, 3.6]
  role: main
- kind: beam
  min: [2.5, 0.0, 3.1]
  max: [2.7, 7.0, 3.6]
  role: secondary
- kind: beam
  min: [5.3, 0.0, 3.1]
  max: [5.5, 7.0, 3.6]
  role: secondary
pipes:
- id: p1
  start: [7.5, 3.05, 1.15]
  end: [3.55, 7.0, 2.45]
  diameter: 0.1
