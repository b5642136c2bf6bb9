format: pipetool/scene-1
name: room_0026
cell: 0.1
room: [9.3, 6.5, 2.8]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.7, 0.7, 2.8]
- kind: column
  min: [0.0, 5.8, 0.0]
  max: [0.7, 6.5, 2.8]
- kind: column
  min: [8.6, 0.0, 0.0]
  max: [9.3, 0.7, 2.8]
- kind: column
  min: [8.6, 5.8, 0.0]
  max: [9.3, 6.5, 2.8]
- kind: column
  min: [4.3, 0.0, 0.0]
  max: [5.0, 0.7, 2.8]
- kind: column
  min: [4.3, 5.8, 0.0]
  max: [5.0, 6.5, 2.8]
- kind: beam
  min: [0.0, 0.0, 2.0]
  max: [9.3, 0.3, 2.8]
  role: main
- kind: beam
  min: [0.0, 6.2, 2.0]
  max: [9.3, 6.5, 2.8]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.0]
  max: [0.3, 6.5, 2.8]
  role: main
- kind: beam
  min: [9.0, 0.0, 2.0]
  max: [9.3, 6.5, 2.8]
  role: main
- kind: beam
  min: [4.5, 0.0, 2.0]
  max: [4.8, 6.5, 2.8]
  role: main
- kind: beam
  min: [2.4, 0.0, 2.2]
  max: [2.6, 6.5, 2.8]
  role: secondary
- kind: beam
  min: [4.8, 0.0, 2.2]
  max: [5.0, 6.5, 2.8]
  role: secondary
- kind: beam
  min: [7.8, 0.0, 2.2]
  max: [8.0, 6.5, 2.8]
  role: secondary
pipes:
- id: p1
  start: [6.75, 0.0, 1.05]
  end: [9.3, 4.45, 0.55]
  diameter: 0.1
