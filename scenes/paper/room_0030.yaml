format: pipetool/scene-1
name: room_0030
cell: 0.1
room: [9.3, 5.2, 3.1]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.4, 0.4, 3.1]
- kind: column
  min: [0.0, 4.8, 0.0]
  max: [0.4, 5.2, 3.1]
- kind: column
  min: [8.9, 0.0, 0.0]
  max: [9.3, 0.4, 3.1]
- kind: column
  min: [8.9, 4.8, 0.0]
  max: [9.3, 5.2, 3.1]
- kind: column
  min: [4.2, 0.0, 0.0]
  max: [4.6, 0.4, 3.1]
- kind: column
  min: [4.2, 4.8, 0.0]
  max: [4.6, 5.2, 3.1]
- kind: beam
  min: [0.0, 0.0, 2.5]
  max: [9.3, 0.4, 3.1]
  role: main
- kind: beam
  min: [0.0, 4.8, 2.5]
  max: [9.3, 5.2, 3.1]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.5]
  max: [0.4, 5.2, 3.1]
  role: main
- kind: beam
  min: [8.9, 0.0, 2.5]
  max: [9.3, 5.2, 3.1]
  role: main
- kind: beam
  min: [4.2, 0.0, 2.5]
  max: [4.6, 5.2, 3.1]
  role: main
- kind: beam
  min: [0.0, 2.6, 2.7]
  max: [9.3, 2.8, 3.1]
  role: secondary
pipes:
- id: p1
  start: [5.05, 5.2, 1.05]
  end: [4.95, 0.0, 0.55]
  diameter: 0.1
