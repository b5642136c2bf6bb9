format: pipetool/scene-1
name: room_0080
cell: 0.1
room: [9.1, 10.0, 3.3]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.5, 0.5, 3.3]
- kind: column
  min: [0.0, 9.5, 0.0]
  max: [0.5, 10.0, 3.3]
- kind: column
  min: [0.0, 4.5, 0.0]
  max: [0.5, 5.0, 3.3]
- kind: column
  min: [8.6, 0.0, 0.0]
  max: [9.1, 0.5, 3.3]
- kind: column
  min: [8.6, 9.5, 0.0]
  max: [9.1, 10.0, 3.3]
- kind: column
  min: [8.6, 4.5, 0.0]
  max: [9.1, 5.0, 3.3]
- kind: column
  min: [4.4, 0.0, 0.0]
  max: [4.9, 0.5, 3.3]
- kind: column
  min: [4.4, 9.5, 0.0]
  max: [4.9, 10.0, 3.3]
- kind: beam
  min: [0.0, 0.0, 2.7]
  max: [9.1, 0.3, 3.3]
  role: main
- kind: beam
  min: [0.0, 9.7, 2.7]
  max: [9.1, 10.0, 3.3]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.7]
  max: [0.3, 10.0, 3.3]
  role: main
- kind: beam
  min: [8.8, 0.0, 2.7]
  max: [9.1, 10.0, 3.3]
  role: main
- kind: beam
  min: [4.5, 0.0, 2.7]
  max: [4.8, 10.0, 3.3]
  role: main
- kind: beam
  min: [0.0, 4.6, 2.7]
  max: [9.1, 4.9, 3.3]
  role: main
- kind: beam
  min: [3.2, 0.0, 2.9]
  max: [3.4, 10.0, 3.3]
  role: secondary
- kind: beam
  min: [6.7, 0.0, 2.9]
  max: [6.9, 10.0, 3.3]
  role: secondary
pipes:
- id: p1
  start: [0.0, 3.35, 0.25]
  end: [2.75, 10.0, 1.85]
  diameter: 0.1
