format: pipetool/scene-1
name: room_0022
cell: 0.1
room: [9.9, 6.1, 3.4]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.7, 0.7, 3.4]
- kind: column
  min: [0.0, 5.4, 0.0]
  max: [0.7, 6.1, 3.4]
- kind: column
  min: [9.2, 0.0, 0.0]
  max: [9.9, 0.7, 3.4]
- kind: column
  min: [9.2, 5.4, 0.0]
  max: [9.9, 6.1, 3.4]
- kind: column
  min: [4.6, 0.0, 0.0]
  max: [5.3, 0.7, 3.4]
- kind: column
  min: [4.6, 5.4, 0.0]
  max: [5.3, 6.1, 3.4]
- kind: beam
  min: [0.0, 0.0, 2.6]
  max: [9.9, 0.4, 3.4]
  role: main
- kind: beam
  min: [0.0, 5.7, 2.6]
  max: [9.9, 6.1, 3.4]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.6]
  max: [0.4, 6.1, 3.4]
  role: main
- kind: beam
  min: [9.5, 0.0, 2.6]
  max: [9.9, 6.1, 3.4]
  role: main
- kind: beam
  min: [4.7, 0.0, 2.6]
  max: [5.1, 6.1, 3.4]
  role: main
- kind: beam
  min: [0.0, 2.5, 2.8]
  max: [9.9, 2.7, 3.4]
  role: secondary
pipes:
- id: p1
  start: [9.9, 1.95, 0.75]
  end: [6.35, 0.0, 1.45]
  diameter: 0.1
