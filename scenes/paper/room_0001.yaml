format: pipetool/scene-1
name: room_0001
cell: 0.1
room: [9.6, 5.4, 3.4]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.4, 0.4, 3.4]
- kind: column
  min: [0.0, 5.0, 0.0]
  max: [0.4, 5.4, 3.4]
- kind: column
  min: [9.2, 0.0, 0.0]
  max: [9.6, 0.4, 3.4]
- kind: column
  min: [9.2, 5.0, 0.0]
  max: [9.6, 5.4, 3.4]
- kind: column
  min: [4.3, 0.0, 0.0]
  max: [4.7, 0.4, 3.4]
- kind: column
  min: [4.3, 5.0, 0.0]
  max: [4.7, 5.4, 3.4]
- kind: beam
  min: [0.0, 0.0, 2.7]
  max: [9.6, 0.4, 3.4]
  role: main
- kind: beam
  min: [0.0, 5.0, 2.7]
  max: [9.6, 5.4, 3.4]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.7]
  max: [0.4, 5.4, 3.4]
  role: main
- kind: beam
  min: [9.2, 0.0, 2.7]
  max: [9.6, 5.4, 3.4]
  role: main
- kind: beam
  min: [4.3, 0.0, 2.7]
  max: [4.7, 5.4, 3.4]
  role: main
- kind: beam
  min: [0.0, 3.0, 2.9]
  max: [9.6, 3.2, 3.4]
  role: secondary
pipes:
- id: p1
  start: [0.0, 2.25, 1.35]
  end: [5.25, 0.0, 0.45]
  diameter: 0.1
