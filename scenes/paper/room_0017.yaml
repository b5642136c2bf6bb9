format: pipetool/scene-1
name: room_0017
cell: 0.1
room: [8.3, 9.0, 3.5]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.7, 0.7, 3.5]
- kind: column
  min: [0.0, 8.3, 0.0]
  max: [0.7, 9.0, 3.5]
- kind: column
  min: [0.0, 3.9, 0.0]
  max: [0.7, 4.6, 3.5]
- kind: column
  min: [7.6, 0.0, 0.0]
  max: [8.3, 0.7, 3.5]
- kind: column
  min: [7.6, 8.3, 0.0]
  max: [8.3, 9.0, 3.5]
- kind: column
  min: [7.6, 3.9, 0.0]
  max: [8.3, 4.6, 3.5]
- kind: column
  min: [3.4, 0.0, 0.0]
  max: [4.1, 0.7, 3.5]
- kind: column
  min: [3.4, 8.3, 0.0]
  max: [4.1, 9.0, 3.5]
- kind: beam
  min: [0.0, 0.0, 2.7]
  max: [8.3, 0.3, 3.5]
  role: main
- kind: beam
  min: [0.0, 8.7, 2.7]
  max: [8.3, 9.0, 3.5]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.7]
  max: [0.3, 9.0, 3.5]
  role: main
- kind: beam
  min: [8.0, 0.0, 2.7]
  max: [8.3, 9.0, 3.5]
  role: main
- kind: beam
  min: [3.6, 0.0, 2.7]
  max: [3.9, 9.0, 3.5]
  role: main
- kind: beam
  min: [0.0, 4.1, 2.7]
  max: [8.3, 4.4, 3.5]
  role: main
- kind: beam
  min: [3.4, 0.0, 3.2]
  max: [3.6, 9.0, 3.5]
  role: secondary
- kind: beam
  min: [5.6, 0.0, 3.2]
  max: [5.8, 9.0, 3.5]
  role: secondary
pipes:
- id: p1
  start: [2.95, 9.0, 1.55]
  end: [0.0, 6.75, 2.15]
  diameter: 0.1
